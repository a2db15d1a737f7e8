#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace reachgraph::api {

/// One broken (or suspicious) field of a request: an RFC 6901 JSON pointer and what is wrong.
struct FieldError {
  std::string pointer;
  std::string message;
};

/// Escapes one reference token of a JSON pointer per RFC 6901 ("~" as "~0", "/" as "~1").
std::string escapePointerToken(std::string_view token);

/// Thrown when a request body is refused: kSyntax when it is not strict JSON, kInvalid when it is
/// JSON that breaks the contract (then errors() names every broken field).
class RequestError : public std::runtime_error {
 public:
  enum class Kind {
    kSyntax,   ///< not strict JSON (the server answers 400)
    kInvalid,  ///< valid JSON that breaks the contract (the server answers 422)
    kBusy,     ///< not judged: a resource it needs (the mesh importer) is taken; try again (503)
  };

  RequestError(Kind kind, const std::string& detail, std::vector<FieldError> errors = {});

  Kind kind() const { return kind_; }
  const std::vector<FieldError>& errors() const { return errors_; }

 private:
  Kind kind_;
  std::vector<FieldError> errors_;
};

/// The RFC 9457 problem body of the error (type, title, detail, errors[]) without `status`,
/// which the server adds from the kind.
nlohmann::json problemJson(const RequestError& error);

}  // namespace reachgraph::api
