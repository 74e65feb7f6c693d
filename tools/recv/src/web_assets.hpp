#pragma once
// The live page's files, built into the program (tools/recv/web, and the charting library npm
// installed from tools/recv/web/package-lock.json): no files to install or find at run time.
#include <span>
#include <string_view>

namespace driftless::recv {

struct WebAsset {
  std::string_view path;  // "/", "/live.js", ...
  std::string_view content_type;
  std::string_view body;
};

[[nodiscard]] std::span<const WebAsset> web_assets();

}  // namespace driftless::recv
