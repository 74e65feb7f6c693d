#include "signature_gate.hpp"

#include "receive_summary.hpp"

namespace driftless::recv {

bool SignatureGate::admit(const mav::Frame& frame) {
  if (!key_) return true;
  const mav::SignatureVerdict verdict = mav::judge_signature(frame, guard_);
  counts_.count(verdict);
  return verdict == mav::SignatureVerdict::accepted;
}

std::string SignatureGate::summary(const mav::ParserStats& stats) const {
  std::string text;
  if (!key_) {
    if (stats.signed_frames > 0) {
      text += "signatures (not checked: no --signing-key):\n";
      summary_line(text, "signed frames", stats.signed_frames);
    }
    return text;
  }
  text += "signatures (--signing-key):\n";
  summary_line(text, "frames accepted", counts_.accepted);
  summary_line(text, "refused: signature wrong", stats.signature_errors);
  summary_line(text, "refused: unsigned", counts_.unsigned_frames);
  summary_line(text, "refused: replayed", counts_.replayed);
  summary_line(text, "refused: too old", counts_.too_old);
  return text;
}

std::string SignatureGate::unchecked_warning(const mav::ParserStats& stats) const {
  if (key_ || stats.signed_frames == 0) return {};
  return std::to_string(stats.signed_frames) +
         " frames were signed and their signatures not checked; give --signing-key with the unit's key file "
         "so that only the unit's frames, undamaged, are used";
}

}  // namespace driftless::recv
