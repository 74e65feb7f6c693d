#include "serve_address.hpp"

#include <charconv>

namespace driftless::recv {

std::optional<ServeAddress> parse_serve_address(const std::string& text, std::string& error) {
  ServeAddress where;
  std::string port_text = text;
  if (const auto colon = text.rfind(':'); colon != std::string::npos) {
    std::string host = text.substr(0, colon);
    port_text = text.substr(colon + 1);
    if (host.size() >= 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
    if (host.empty()) {
      error = "'" + text + "': the address before ':' is empty (leave out 'ADDR:' for loopback)";
      return std::nullopt;
    }
    if (host.find_first_of(" /[]") != std::string::npos) {
      error = "'" + text + "': '" + host + "' is not a host name or IP address";
      return std::nullopt;
    }
    where.host = host;
  }
  int port = -1;
  const char* end = port_text.data() + port_text.size();
  const auto [stop, ec] = std::from_chars(port_text.data(), end, port);
  if (port_text.empty() || ec != std::errc{} || stop != end || port < 0 || port > 65535) {
    error = "'" + text + "': the port must be a number from 0 to 65535 (0: any free port)";
    return std::nullopt;
  }
  where.port = port;
  return where;
}

}  // namespace driftless::recv
