#pragma once

#include <string_view>
#include <vector>

namespace reachgraph::server {

/// One file of the web page (web/dist, built from web/src), compiled into
/// the binary as the OpenAPI document is: the page fetches nothing from
/// outside the server, and the server reads no file to serve it.
struct WebAsset {
  std::string_view path;  ///< where it is served: "/" or "/assets/..."
  std::string_view content_type;
  std::string_view bytes;
};

/// Every file of the page.
const std::vector<WebAsset>& webAssets();

}  // namespace reachgraph::server
