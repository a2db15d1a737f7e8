#include "planning/detail/sha256.h"

#include <openssl/evp.h>
#include <stdexcept>

namespace reachgraph::detail {

Digest256 sha256(std::string_view bytes) {
  Digest256 digest{};
  unsigned int length = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), digest.data(), &length, EVP_sha256(), nullptr) != 1 ||
      length != digest.size()) {
    throw std::runtime_error("SHA-256 failed");
  }
  return digest;
}

}  // namespace reachgraph::detail
