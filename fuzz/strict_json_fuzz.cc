// The strict JSON decoder: any bytes give a value or a JsonSyntaxError, and
// a value it accepts is one nlohmann-json reads back the same from its text.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "api/strict_json.h"

#include <nlohmann/json.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  nlohmann::json value;
  try {
    value = reachgraph::api::parseStrictJson(text);
  } catch (const reachgraph::api::JsonSyntaxError&) {
    return 0;
  }
  // Accepted text is valid UTF-8 with no duplicate names: it dumps without
  // throwing and parses back to an equal value.
  if (nlohmann::json::parse(value.dump()) != value) __builtin_trap();
  return 0;
}
