#pragma once
// What driftless-recv lets through when it holds the unit's signing key (--signing-key): only
// frames signed with it and newer than the last from their stream. A frame damaged on the link
// whose CRC-16 matches by chance (about 1 in 65 536 damaged frames) then still fails its 48-bit
// signature, so no damaged sample reaches corrected.csv. Without a key every frame passes and the
// signed ones are counted as not checked.
#include <optional>
#include <string>

#include "driftless/mavlink/frame.hpp"
#include "driftless/mavlink/parser.hpp"
#include "driftless/mavlink/signing.hpp"

namespace driftless::recv {

class SignatureGate {
 public:
  explicit SignatureGate(std::optional<mav::SigningKey> key) : key_(key) {}

  [[nodiscard]] const std::optional<mav::SigningKey>& key() const { return key_; }
  // True when the frame may be used.
  bool admit(const mav::Frame& frame);
  [[nodiscard]] const mav::SignatureCounts& counts() const { return counts_; }

  // Lines for the end-of-run summary; `stats` gives the signatures the parser refused.
  [[nodiscard]] std::string summary(const mav::ParserStats& stats) const;
  // A warning when signed frames came and nobody checked them; empty otherwise.
  [[nodiscard]] std::string unchecked_warning(const mav::ParserStats& stats) const;

 private:
  std::optional<mav::SigningKey> key_;
  // The laptop has no trustworthy notion of the unit's time (a recording may be old), so every
  // new stream is taken and only streams seen before are protected against replays.
  mav::ReplayGuard guard_{0};
  mav::SignatureCounts counts_;
};

}  // namespace driftless::recv
