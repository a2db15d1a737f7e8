#include "server/server_caches.h"

namespace reachgraph::server {

ServerCaches& ServerCaches::process() {
  static ServerCaches caches;
  return caches;
}

}  // namespace reachgraph::server
