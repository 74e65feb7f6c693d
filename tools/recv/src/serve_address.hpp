#pragma once
// --serve [ADDR:]PORT: where the live page listens. Loopback unless the user names an address,
// since the page shows the unit's data to whoever can reach it.
#include <optional>
#include <string>

namespace driftless::recv {

struct ServeAddress {
  std::string host = "127.0.0.1";
  int port = 0;  // 0: the system picks a free port (the URL printed at start names it)
};

// Parses "8080", "127.0.0.1:8080", "0.0.0.0:8080", "[::1]:8080" or "localhost:8080"; nothing for
// anything else, with `error` saying why.
[[nodiscard]] std::optional<ServeAddress> parse_serve_address(const std::string& text, std::string& error);

}  // namespace driftless::recv
