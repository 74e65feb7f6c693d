// The hardware boards of a build configured with DRIFTLESS_WITH_HARDWARE=OFF: there are none, and
// asking for one says how to get them.
#include "hardware_board.hpp"

namespace driftless::app {

HardwareBoard::~HardwareBoard() = default;

bool hardware_backends_built() { return false; }

std::unique_ptr<HardwareBoard> open_hardware_board(const std::string& hal, const fw::UnitConfig&, std::string& error) {
  error = "this build has no hardware backends (--hal " + hal +
          "): it was configured with -DDRIFTLESS_WITH_HARDWARE=OFF; install libgpiod-dev and libhidapi-dev and configure with "
          "-DDRIFTLESS_WITH_HARDWARE=ON";
  return nullptr;
}

}  // namespace driftless::app
