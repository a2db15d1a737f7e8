// base64: decoding any text never fails but by nullopt; whatever decodes
// encodes back to the same text (the reader takes canonical base64 only),
// and any bytes survive a round trip.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "api/base64.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  if (const auto decoded = reachgraph::api::decodeBase64(bytes)) {
    if (reachgraph::api::encodeBase64(*decoded) != bytes) __builtin_trap();
  }
  const auto round_trip = reachgraph::api::decodeBase64(reachgraph::api::encodeBase64(bytes));
  if (!round_trip || *round_trip != bytes) __builtin_trap();
  return 0;
}
