#pragma once
// What a person watching sees while frames arrive: the terminal's status line and, with --serve,
// the live page's feed. The receive loops update this one thing.
#include "driftless/mavlink/parser.hpp"
#include "driftless/runfiles/stream_rows.hpp"
#include "live_feed.hpp"
#include "status_line.hpp"

namespace driftless::recv {

class ReceptionView {
 public:
  explicit ReceptionView(LiveFeed* live) : live_(live) {}

  void update(const mav::ParserStats& stats, const run::StreamRows& rows, bool force = false) {
    line_.update(stats, rows, force);
    if (live_ != nullptr) live_->link(stats, rows);
  }
  void close() { line_.close(); }

 private:
  StatusLine line_;
  LiveFeed* live_;
};

}  // namespace driftless::recv
