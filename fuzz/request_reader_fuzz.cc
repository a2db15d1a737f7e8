// The plan request reader over strict JSON: any bytes give a request or a
// RequestError whose problem document can be written.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "api/json_text.h"
#include "api/request_error.h"
#include "api/request_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const reachgraph::api::ReadRequest read = reachgraph::api::parsePlanRequest(text);
    (void)read;
  } catch (const reachgraph::api::RequestError& error) {
    (void)reachgraph::api::jsonText(reachgraph::api::problemJson(error));
  }
  return 0;
}
