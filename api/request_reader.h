#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "api/request_error.h"
#include "planning/geometry/mesh_loader.h"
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

/// How a request is read, beyond the contract itself.
struct ReadOptions {
  /// What each mesh (an object's, an inline robot's) may cost; among it, how
  /// long to wait for an importer when all are busy.
  MeshLimits mesh;
};

/// Validates a parsed plan request body against api-v1 and converts it, building an inline cell's
/// robots. Throws RequestError: kInvalid naming every broken field by its JSON pointer, kBusy when
/// a mesh could not be imported within options.mesh.slot_wait_seconds.
ReadRequest readPlanRequest(const nlohmann::json& body, const ReadOptions& options = {});

/// Parses the text as strict JSON, then reads it as readPlanRequest does. Throws RequestError:
/// kSyntax when the text is not strict JSON, kInvalid when it breaks the contract, kBusy as above.
ReadRequest parsePlanRequest(std::string_view text, const ReadOptions& options = {});

}  // namespace reachgraph::api
