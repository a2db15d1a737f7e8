#pragma once

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "api/request_error.h"
#include "api/request_reader.h"
#include "planning/geometry/mesh_loader.h"

#include <nlohmann/json.hpp>

namespace reachgraph::api::detail {

using Json = nlohmann::json;

/// The pointer to the member `name` of the value at `pointer`, the name escaped per RFC 6901.
std::string member(const std::string& pointer, std::string_view name);

/// The pointer to the element `index` of the array at `pointer`.
std::string element(const std::string& pointer, std::size_t index);

/// The text as a JSON string, so that a message can quote whatever the client sent.
std::string inQuotes(std::string_view text);

std::string joined(const std::vector<std::string>& names);

/// A list of errors or warnings that keeps the first kMaxListed and counts the rest.
class FieldList {
 public:
  void add(std::string pointer, std::string message);
  std::size_t count() const { return count_; }
  std::vector<FieldError> sorted() const;

 private:
  std::vector<FieldError> fields_;
  std::size_t count_ = 0;
};

/// One request's reading: the options it is read with and the errors and warnings found so far,
/// which the readers of its parts share, so that a client learns of every broken field at once.
/// The typed field readers report into it and return nullopt (or false) for a broken field.
class ReadContext {
 public:
  explicit ReadContext(const ReadOptions& options) : options_(options) {}

  const ReadOptions& options() const { return options_; }

  void error(std::string pointer, std::string message) {
    errors_.add(std::move(pointer), std::move(message));
  }
  void warn(std::string pointer, std::string message) {
    warnings_.add(std::move(pointer), std::move(message));
  }
  std::size_t errorCount() const { return errors_.count(); }
  std::vector<FieldError> warnings() const { return warnings_.sorted(); }

  /// Throws the kInvalid RequestError that lists the errors found so far.
  [[noreturn]] void fail() const;

  bool expectObject(const Json& value, const std::string& pointer);
  bool expectArray(const Json& value, const std::string& pointer, const std::string& of);

  /// Every member not in `allowed` is an error at its own pointer: a misspelled option must
  /// never be ignored silently.
  void onlyMembers(const Json& object, const std::string& pointer,
                   std::initializer_list<const char*> allowed);

  const Json* required(const Json& object, const std::string& pointer, const char* name);
  const Json* optional(const Json& object, const char* name) const;

  std::optional<double> number(const Json& value, const std::string& pointer);
  std::optional<double> positive(const Json& value, const std::string& pointer);
  std::optional<double> requiredPositive(const Json& object, const std::string& pointer,
                                         const char* name);

  /// An integer in [low, high]. A number written with a fraction or exponent counts when its
  /// value is a whole number a double holds exactly (JSON Schema's "integer" says the same).
  std::optional<std::int64_t> integer(const Json& value, const std::string& pointer,
                                      std::int64_t low, std::int64_t high,
                                      const std::string& range);

  std::optional<std::string> string(const Json& value, const std::string& pointer,
                                    bool allow_empty = false);
  std::optional<std::string> requiredString(const Json& object, const std::string& pointer,
                                            const char* name);
  std::optional<std::string> identifier(const Json& value, const std::string& pointer);
  /// The decoded bytes.
  std::optional<std::string> base64(const Json& value, const std::string& pointer);
  std::optional<MeshFormat> meshFormat(const Json& value, const std::string& pointer);

 private:
  const ReadOptions& options_;
  FieldList errors_;
  FieldList warnings_;
};

}  // namespace reachgraph::api::detail
