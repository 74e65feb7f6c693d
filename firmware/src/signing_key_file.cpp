#include "driftless/firmware/signing_key_file.hpp"

#include <fstream>
#include <sstream>

namespace driftless::fw {

SigningKeyLoad parse_signing_key_text(std::string_view text) {
  SigningKeyLoad out;
  std::optional<std::string_view> key_line;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
    while (!line.empty() && (line.front() == ' ' || line.front() == '\t')) line.remove_prefix(1);
    while (!line.empty() && (line.back() == ' ' || line.back() == '\t' || line.back() == '\r')) line.remove_suffix(1);
    if (line.empty() || line.front() == '#') continue;
    if (key_line) {
      out.error = "holds more than one key line";
      return out;
    }
    key_line = line;
  }
  if (!key_line) {
    out.error = "holds no key (64 hexadecimal digits expected)";
    return out;
  }
  out.key = mav::parse_signing_key_hex(*key_line);
  if (!out.key) {
    out.error = key_line->size() == 2 * mav::signing_key_length
                    ? "is not a usable key: 64 hexadecimal digits, not all zero, expected"
                    : "is not a key: 64 hexadecimal digits expected, the line has " + std::to_string(key_line->size()) +
                          " characters";
  }
  return out;
}

SigningKeyLoad load_signing_key_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {std::nullopt, "cannot read the signing key file " + path};
  std::ostringstream text;
  text << in.rdbuf();
  SigningKeyLoad load = parse_signing_key_text(text.str());
  if (!load.key) load.error = "the signing key file " + path + " " + load.error;
  return load;
}

}  // namespace driftless::fw
