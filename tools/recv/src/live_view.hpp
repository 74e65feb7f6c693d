#pragma once
// The live page of driftless-recv --serve: a web server on its own threads that serves the page,
// its scripts and the feed's updates as server-sent events (GET /events).
#include <memory>
#include <string>

#include "live_feed.hpp"
#include "serve_address.hpp"

namespace driftless::recv {

class LiveView {
 public:
  virtual ~LiveView() = default;
  // "http://127.0.0.1:8080/"
  [[nodiscard]] virtual std::string url() const = 0;
  // Ends the open event streams and stops listening; waits for the server's threads.
  virtual void stop() = 0;
};

// Listens and starts serving `feed`. Throws cli::Stop when the address cannot be bound (or when
// this build has no live view).
[[nodiscard]] std::unique_ptr<LiveView> start_live_view(LiveFeed& feed, const ServeAddress& where);

}  // namespace driftless::recv
