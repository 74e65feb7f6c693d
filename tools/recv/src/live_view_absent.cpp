// A build without the live view (-DDRIFTLESS_LIVE_VIEW=OFF: no cpp-httplib or npm there).
#include "driftless/cli/cli.hpp"
#include "live_view.hpp"

namespace driftless::recv {

std::unique_ptr<LiveView> start_live_view(LiveFeed&, const ServeAddress&) {
  throw cli::Stop{cli::kBadCommandLine,
                  "--serve: this driftless-recv was built without the live view (configured with "
                  "-DDRIFTLESS_LIVE_VIEW=OFF); build it with cpp-httplib and npm to serve the page"};
}

}  // namespace driftless::recv
