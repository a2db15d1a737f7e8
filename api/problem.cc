#include "api/problem.h"

#include "planning/detail/utf8.h"

namespace reachgraph::api {

std::string validUtf8(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t length = reachgraph::detail::utf8SequenceLength(text, i);
    if (length > 0) {
      out.append(text.substr(i, length));
      i += length;
    } else {
      out += "\xEF\xBF\xBD";
      ++i;
    }
  }
  return out;
}

nlohmann::json problemDocument(std::string_view type, const std::string& title, int status,
                               const std::string& detail, const std::vector<FieldError>& errors) {
  nlohmann::json fields = nlohmann::json::array();
  for (const FieldError& field : errors)
    fields.push_back(
        {{"pointer", validUtf8(field.pointer)}, {"message", validUtf8(field.message)}});
  return {{"type", "urn:reachgraph:problem:" + std::string(type)},
          {"title", validUtf8(title)},
          {"status", status},
          {"detail", validUtf8(detail)},
          {"errors", std::move(fields)}};
}

int problemStatus(const RequestError& error) {
  switch (error.kind()) {
    case RequestError::Kind::kSyntax:
      return 400;
    case RequestError::Kind::kInvalid:
      return 422;
    case RequestError::Kind::kBusy:
      return 503;
  }
  return 422;
}

nlohmann::json problemDocument(const RequestError& error) {
  nlohmann::json problem = problemJson(error);
  problem["status"] = problemStatus(error);
  return problem;
}

}  // namespace reachgraph::api
