#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "api/request_error.h"
#include "planning/plan_request.h"

#include <nlohmann/json.hpp>

namespace reachgraph::api {

/// The most objects a request (or an inline cell's fixed list, or a hand) may hold.
inline constexpr std::size_t kMaxObjects = 1000;
/// The most grasps an object's list may hold.
inline constexpr std::size_t kMaxGrasps = 1000;

/// A plan request that passed validation, with what was accepted but is worth telling the client
/// (a quaternion normalised, a robot without a disposal pose).
struct ReadRequest {
  PlanRequest request;
  std::vector<FieldError> warnings;
};

/// Validates a parsed plan request body against api-v1 and converts it, building an inline cell's
/// robots. Throws RequestError (kInvalid) naming every broken field by its JSON pointer.
ReadRequest readPlanRequest(const nlohmann::json& body);

/// Parses the text as strict JSON, then reads it as readPlanRequest does. Throws RequestError:
/// kSyntax when the text is not strict JSON, kInvalid when it breaks the contract.
ReadRequest parsePlanRequest(std::string_view text);

}  // namespace reachgraph::api
