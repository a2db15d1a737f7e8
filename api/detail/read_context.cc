#include "api/detail/read_context.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "api/base64.h"

namespace reachgraph::api::detail {

namespace {

constexpr std::size_t kMaxIdLength = 64;
// Doubles hold every integer up to 2^53 exactly; above that "1e18" may not be the integer meant.
constexpr double kMaxExactInteger = 9007199254740992.0;
// A body of 8 MiB can hold millions of broken elements: list this many, count the rest.
constexpr std::size_t kMaxListed = 200;

bool isIdentifier(const std::string& text) {
  if (text.empty() || text.size() > kMaxIdLength) return false;
  return std::all_of(text.begin(), text.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-';
  });
}

// Orders pointers as the document reads: token by token, array indices numerically.
bool pointerLess(const std::string& a, const std::string& b) {
  std::size_t i = 0;
  std::size_t j = 0;
  while (i < a.size() && j < b.size()) {
    const std::size_t a_end = std::min(a.find('/', i + 1), a.size());
    const std::size_t b_end = std::min(b.find('/', j + 1), b.size());
    const std::string_view ta = std::string_view(a).substr(i, a_end - i);
    const std::string_view tb = std::string_view(b).substr(j, b_end - j);
    if (ta != tb) {
      const auto digits = [](std::string_view t) {
        return t.size() > 1 && std::all_of(t.begin() + 1, t.end(), [](char c) {
                 return std::isdigit(static_cast<unsigned char>(c));
               });
      };
      if (digits(ta) && digits(tb) && ta.size() != tb.size()) return ta.size() < tb.size();
      return ta < tb;
    }
    i = a_end;
    j = b_end;
  }
  return a.size() - i < b.size() - j;
}

}  // namespace

std::string member(const std::string& pointer, std::string_view name) {
  return pointer + "/" + escapePointerToken(name);
}

std::string element(const std::string& pointer, std::size_t index) {
  return pointer + "/" + std::to_string(index);
}

std::string inQuotes(std::string_view text) {
  return Json(std::string(text)).dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

void FieldList::add(std::string pointer, std::string message) {
  ++count_;
  if (fields_.size() < kMaxListed) fields_.push_back({std::move(pointer), std::move(message)});
}

std::vector<FieldError> FieldList::sorted() const {
  std::vector<FieldError> out = fields_;
  std::stable_sort(out.begin(), out.end(), [](const FieldError& a, const FieldError& b) {
    return pointerLess(a.pointer, b.pointer);
  });
  return out;
}

void ReadContext::fail() const {
  const std::vector<FieldError> errors = errors_.sorted();
  const std::size_t count = errors_.count();
  std::string detail =
      "the plan request has " + std::to_string(count) + (count == 1 ? " error" : " errors");
  if (!errors.empty()) {
    detail += (count == 1 ? ": " : "; the first: ") +
              (errors.front().pointer.empty() ? std::string("(root)") : errors.front().pointer) +
              ": " + errors.front().message;
  }
  if (count > errors.size()) {
    detail += " (" + std::to_string(errors.size()) + " listed)";
  }
  throw RequestError(RequestError::Kind::kInvalid, detail, errors);
}

// ---- Members and types ---------------------------------------------------------------------

bool ReadContext::expectObject(const Json& value, const std::string& pointer) {
  if (value.is_object()) return true;
  error(pointer, "must be an object, not " + std::string(value.type_name()));
  return false;
}

bool ReadContext::expectArray(const Json& value, const std::string& pointer,
                              const std::string& of) {
  if (value.is_array()) return true;
  error(pointer, "must be an array of " + of + ", not " + std::string(value.type_name()));
  return false;
}

void ReadContext::onlyMembers(const Json& object, const std::string& pointer,
                              std::initializer_list<const char*> allowed) {
  for (const auto& item : object.items()) {
    const bool known = std::any_of(allowed.begin(), allowed.end(),
                                   [&](const char* name) { return item.key() == name; });
    if (known) continue;
    std::string expected;
    for (const char* name : allowed) expected += (expected.empty() ? "" : ", ") + std::string(name);
    error(member(pointer, item.key()), "unknown member; expected one of: " + expected);
  }
}

const Json* ReadContext::required(const Json& object, const std::string& pointer,
                                  const char* name) {
  const auto it = object.find(name);
  if (it != object.end()) return &*it;
  error(member(pointer, name), "is required");
  return nullptr;
}

const Json* ReadContext::optional(const Json& object, const char* name) const {
  const auto it = object.find(name);
  return it == object.end() ? nullptr : &*it;
}

std::optional<double> ReadContext::number(const Json& value, const std::string& pointer) {
  if (!value.is_number()) {
    error(pointer, "must be a number, not " + std::string(value.type_name()));
    return std::nullopt;
  }
  const double number = value.get<double>();
  if (!std::isfinite(number)) {
    error(pointer, "must be a finite number");
    return std::nullopt;
  }
  return number;
}

std::optional<double> ReadContext::positive(const Json& value, const std::string& pointer) {
  const auto read = number(value, pointer);
  if (read && !(*read > 0)) {
    error(pointer, "must be > 0");
    return std::nullopt;
  }
  return read;
}

std::optional<double> ReadContext::requiredPositive(const Json& object, const std::string& pointer,
                                                    const char* name) {
  const Json* value = required(object, pointer, name);
  return value ? positive(*value, member(pointer, name)) : std::nullopt;
}

std::optional<std::int64_t> ReadContext::integer(const Json& value, const std::string& pointer,
                                                 std::int64_t low, std::int64_t high,
                                                 const std::string& range) {
  std::int64_t read = 0;
  if (value.is_number_unsigned()) {
    const auto unsigned_value = value.get<std::uint64_t>();
    if (unsigned_value > static_cast<std::uint64_t>(high)) {
      error(pointer, range);
      return std::nullopt;
    }
    read = static_cast<std::int64_t>(unsigned_value);
  } else if (value.is_number_integer()) {
    read = value.get<std::int64_t>();
  } else if (value.is_number_float()) {
    const double d = value.get<double>();
    if (!std::isfinite(d) || std::floor(d) != d) {
      error(pointer, "must be an integer");
      return std::nullopt;
    }
    if (std::fabs(d) > kMaxExactInteger) {
      const bool in_range = d >= static_cast<double>(low) && d < static_cast<double>(high);
      error(pointer,
            in_range ? "must be written as an integer: above 2^53 a double is not exact" : range);
      return std::nullopt;
    }
    read = static_cast<std::int64_t>(d);
  } else {
    error(pointer, "must be an integer, not " + std::string(value.type_name()));
    return std::nullopt;
  }
  if (read < low || read > high) {
    error(pointer, range);
    return std::nullopt;
  }
  return read;
}

std::optional<std::string> ReadContext::string(const Json& value, const std::string& pointer,
                                               bool allow_empty) {
  if (!value.is_string()) {
    error(pointer, "must be a string, not " + std::string(value.type_name()));
    return std::nullopt;
  }
  const auto& text = value.get_ref<const std::string&>();
  if (text.empty() && !allow_empty) {
    error(pointer, "must not be empty");
    return std::nullopt;
  }
  return text;
}

std::optional<std::string> ReadContext::requiredString(const Json& object,
                                                       const std::string& pointer,
                                                       const char* name) {
  const Json* value = required(object, pointer, name);
  return value ? string(*value, member(pointer, name)) : std::nullopt;
}

std::optional<std::string> ReadContext::identifier(const Json& value, const std::string& pointer) {
  if (!value.is_string()) {
    error(pointer, "must be a string, not " + std::string(value.type_name()));
    return std::nullopt;
  }
  const auto& text = value.get_ref<const std::string&>();
  if (!isIdentifier(text)) {
    error(pointer, "must be 1 to 64 characters of [A-Za-z0-9_.-]");
    return std::nullopt;
  }
  return text;
}

std::optional<std::string> ReadContext::base64(const Json& value, const std::string& pointer) {
  const auto text = string(value, pointer);
  if (!text) return std::nullopt;
  auto bytes = decodeBase64(*text);
  if (!bytes) {
    error(pointer, "is not valid base64 (RFC 4648 alphabet, padded with '=', no whitespace)");
  }
  return bytes;
}

std::optional<MeshFormat> ReadContext::meshFormat(const Json& value, const std::string& pointer) {
  MeshFormat format = MeshFormat::kStl;
  if (!value.is_string() || !parseMeshFormat(value.get_ref<const std::string&>(), &format)) {
    error(pointer, "must be one of: stl, obj, ply, dae");
    return std::nullopt;
  }
  return format;
}

}  // namespace reachgraph::api::detail
