// The live view on cpp-httplib (Debian's libcpp-httplib-dev).
#include <httplib.h>

#include <atomic>
#include <memory>
#include <thread>

#include "driftless/cli/cli.hpp"
#include "live_view.hpp"
#include "web_assets.hpp"

namespace driftless::recv {
namespace {

// A page with nothing new still hears from the server this often, so it can tell a quiet unit
// from a dead link.
constexpr auto kQuietEventInterval = std::chrono::milliseconds(1000);
// Updates are sent at most this often: 10 Hz is smooth to the eye and cheap to draw.
constexpr auto kEventInterval = std::chrono::milliseconds(100);
// Each open event stream holds one of the server's worker threads (at least 8) for as long as it
// is open; beyond this many, a page is told to come back later, so that page loads still get one.
constexpr int kMaxEventStreams = 6;

class HttplibLiveView final : public LiveView {
 public:
  HttplibLiveView(LiveFeed& feed, const ServeAddress& where) : feed_(feed) {
    for (const WebAsset& asset : web_assets()) {
      server_.Get(std::string(asset.path), [asset](const httplib::Request&, httplib::Response& res) {
        res.set_content(asset.body.data(), asset.body.size(), std::string(asset.content_type).c_str());
        res.set_header("Cache-Control", "no-cache");
      });
    }
    server_.Get("/events", [this](const httplib::Request&, httplib::Response& res) { stream_events(res); });
    server_.set_keep_alive_timeout(1);  // so that stop() does not wait on an idle connection
    int port = where.port;
    const bool bound = where.port == 0 ? (port = server_.bind_to_any_port(where.host)) > 0
                                       : server_.bind_to_port(where.host, where.port);
    if (!bound) {
      throw cli::Stop{cli::kBadInput, "--serve " + where.host + ":" + std::to_string(where.port) +
                                          ": cannot listen there (address in use, or not an address of this machine)"};
    }
    const bool ipv6 = where.host.find(':') != std::string::npos;
    url_ = "http://" + (ipv6 ? "[" + where.host + "]" : where.host) + ":" + std::to_string(port) + "/";
    thread_ = std::thread([this] {
      server_.listen_after_bind();
      listening_done_ = true;
    });
  }

  ~HttplibLiveView() override { stop(); }

  [[nodiscard]] std::string url() const override { return url_; }

  void stop() override {
    if (stopping_.exchange(true)) return;
    feed_.release_waiters();  // event streams waiting for news end now, not after their timeout
    // httplib's stop() does nothing until its listen loop has started: a stop right after the
    // start (an input refused at once) would leave that loop in accept() for ever. So stop until
    // the loop has ended.
    while (!listening_done_) {
      server_.stop();
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (thread_.joinable()) thread_.join();
  }

 private:
  void stream_events(httplib::Response& res) {
    res.set_header("Cache-Control", "no-cache");
    if (open_streams_.fetch_add(1) >= kMaxEventStreams) {
      open_streams_.fetch_sub(1);
      res.status = 503;
      res.set_header("Retry-After", "5");
      res.set_content("too many live pages are open on this driftless-recv", "text/plain");
      return;
    }
    auto cursor = std::make_shared<LiveCursor>();
    auto last_sent = std::make_shared<std::chrono::steady_clock::time_point>();
    res.set_chunked_content_provider("text/event-stream", [this, cursor, last_sent](std::size_t, httplib::DataSink& sink) {
      if (stopping_) return false;
      // Pace the updates, then wait for news, but never longer than the quiet interval.
      const auto since_last = std::chrono::steady_clock::now() - *last_sent;
      if (since_last < kEventInterval) std::this_thread::sleep_for(kEventInterval - since_last);
      feed_.wait_for_news(*cursor, std::chrono::duration_cast<std::chrono::milliseconds>(kQuietEventInterval));
      if (stopping_) return false;
      const std::string event = "data: " + feed_.update_json(*cursor) + "\n\n";
      *last_sent = std::chrono::steady_clock::now();
      return sink.write(event.data(), event.size());
    },
    [this](bool) { open_streams_.fetch_sub(1); });
  }

  LiveFeed& feed_;
  httplib::Server server_;
  std::string url_;
  std::thread thread_;
  std::atomic<bool> stopping_{false};
  std::atomic<bool> listening_done_{false};
  std::atomic<int> open_streams_{0};
};

}  // namespace

std::unique_ptr<LiveView> start_live_view(LiveFeed& feed, const ServeAddress& where) {
  return std::make_unique<HttplibLiveView>(feed, where);
}

}  // namespace driftless::recv
