#include "driftless/mavlink/status_text.hpp"

namespace driftless::mav {

std::string_view to_string(MavSeverity severity) {
  switch (severity) {
    case MavSeverity::emergency: return "emergency";
    case MavSeverity::alert: return "alert";
    case MavSeverity::critical: return "critical";
    case MavSeverity::error: return "error";
    case MavSeverity::warning: return "warning";
    case MavSeverity::notice: return "notice";
    case MavSeverity::info: return "info";
    case MavSeverity::debug: return "debug";
  }
  return "unknown severity";
}

}  // namespace driftless::mav
