#pragma once
// The MAVLink signing key as the unit and the laptop tools keep it: a text file whose one line
// that is not empty or a '#' comment holds the 32-byte key as 64 hexadecimal digits. Make one with
//   od -An -tx1 -N32 /dev/urandom | tr -d ' \n' > signing.key && chmod 600 signing.key
// (the board's package makes /etc/driftless/signing.key at installation).
#include <optional>
#include <string>
#include <string_view>

#include "driftless/mavlink/signing.hpp"

namespace driftless::fw {

struct SigningKeyLoad {
  std::optional<mav::SigningKey> key;
  std::string error;  // says what is wrong when key is empty
};

[[nodiscard]] SigningKeyLoad parse_signing_key_text(std::string_view text);
[[nodiscard]] SigningKeyLoad load_signing_key_file(const std::string& path);

}  // namespace driftless::fw
