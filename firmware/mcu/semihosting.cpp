#include "semihosting.hpp"

#include <cstdint>

namespace driftless::mcu {

void semihosting_exit(int status) {
  // SYS_EXIT_EXTENDED (0x20) carries the status on 32-bit Arm, where plain SYS_EXIT carries only
  // the reason; ADP_Stopped_ApplicationExit (0x20026) is a normal end.
  const std::uint32_t block[2] = {0x20026u, static_cast<std::uint32_t>(status)};
  register std::uint32_t operation asm("r0") = 0x20u;
  register const std::uint32_t* parameter asm("r1") = block;
  asm volatile("bkpt 0xAB" : "+r"(operation) : "r"(parameter) : "memory");
  for (;;) {
  }
}

}  // namespace driftless::mcu
