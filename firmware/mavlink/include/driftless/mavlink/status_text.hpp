#pragma once
// STATUSTEXT's chunking (MAVLink 2): a text longer than one frame's 50 characters goes out as
// chunks that share a non-zero id, chunk_seq counting from 0, the last one holding a null (a
// text of an exact multiple of 50 ends with an empty chunk). A text that fits one frame has id 0.
// Both ends are here so that the unit and the laptop agree on them; neither allocates.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "driftless/mavlink/dialect.hpp"

namespace driftless::mav {

inline constexpr std::size_t kStatusTextChunkLength = 50;
// What one text may span; beyond it the sender leaves the rest out and the receiver marks it cut.
inline constexpr std::size_t kStatusTextMaxChunks = 16;
inline constexpr std::size_t kStatusTextMaxLength = kStatusTextMaxChunks * kStatusTextChunkLength - 1;

// Calls emit(const msg::Statustext&) for each frame of `text`; `id` (not 0) names its chunks.
template <typename Emit>
void status_text_chunks(MavSeverity severity, std::string_view text, std::uint16_t id, Emit&& emit) {
  msg::Statustext m;
  m.severity = static_cast<std::uint8_t>(severity);
  text = text.substr(0, kStatusTextMaxLength);
  if (text.size() <= kStatusTextChunkLength) {
    std::copy(text.begin(), text.end(), m.text.begin());
    emit(m);
    return;
  }
  m.id = id;
  for (std::size_t offset = 0;; offset += kStatusTextChunkLength) {
    const std::string_view part = text.substr(offset, kStatusTextChunkLength);
    m.text.fill('\0');
    std::copy(part.begin(), part.end(), m.text.begin());
    emit(m);
    if (part.size() < kStatusTextChunkLength) return;  // this chunk held the null
    ++m.chunk_seq;
  }
}

struct StatusText {
  MavSeverity severity = MavSeverity::info;
  std::string_view text;  // valid during the callback only
  // False when a chunk of it never came (lost on the link) or it was longer than the receiver holds.
  bool complete = true;
};

// Puts chunked STATUSTEXTs together again.
class StatusTextAssembler {
 public:
  // Calls on_text(const StatusText&) for each text this frame completes. A text whose last chunk
  // never came is delivered, incomplete, when another text starts or at finish().
  template <typename OnText>
  void add(const msg::Statustext& m, OnText&& on_text) {
    const auto n = static_cast<std::size_t>(std::find(m.text.begin(), m.text.end(), '\0') - m.text.begin());
    const std::string_view part(m.text.data(), n);
    if (m.id == 0) {
      finish(on_text);
      on_text(StatusText{static_cast<MavSeverity>(m.severity), part, true});
      return;
    }
    if (pending_ && m.id != id_) finish(on_text);
    if (!pending_) {
      pending_ = true;
      id_ = m.id;
      severity_ = static_cast<MavSeverity>(m.severity);
      length_ = 0;
      next_chunk_ = 0;
      lost_ = false;
    }
    if (m.chunk_seq < next_chunk_) return;  // a repeat
    if (m.chunk_seq != next_chunk_) lost_ = true;
    next_chunk_ = static_cast<std::uint16_t>(m.chunk_seq + 1);
    const std::size_t room = buffer_.size() - length_;
    if (part.size() > room) lost_ = true;
    const std::size_t take = std::min(part.size(), room);
    std::copy(part.begin(), part.begin() + static_cast<std::ptrdiff_t>(take), buffer_.begin() + static_cast<std::ptrdiff_t>(length_));
    length_ += take;
    if (n < kStatusTextChunkLength) deliver(on_text, true);
  }

  // Delivers a text still waiting for its last chunk (the end of a stream), marked incomplete.
  template <typename OnText>
  void finish(OnText&& on_text) {
    deliver(on_text, false);
  }

 private:
  template <typename OnText>
  void deliver(OnText& on_text, bool last_chunk_came) {
    if (!pending_) return;
    pending_ = false;
    on_text(StatusText{severity_, std::string_view(buffer_.data(), length_), last_chunk_came && !lost_});
  }

  std::array<char, kStatusTextMaxChunks * kStatusTextChunkLength> buffer_{};
  std::size_t length_ = 0;
  std::uint16_t id_ = 0;
  std::uint16_t next_chunk_ = 0;
  MavSeverity severity_ = MavSeverity::info;
  bool pending_ = false;
  bool lost_ = false;
};

// "critical", "error", …: RFC 5424's names.
std::string_view to_string(MavSeverity severity);

}  // namespace driftless::mav
