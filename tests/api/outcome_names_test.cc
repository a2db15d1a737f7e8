#include "api/outcome_names.h"

#include <fstream>
#include <set>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

namespace reachgraph {
namespace {

// The result schema's words for an unsolved target's reason.
std::set<std::string> schemaReasons() {
  std::ifstream file(std::string(REACHGRAPH_SCHEMAS_DIR) + "/result.schema.json");
  REQUIRE(file);
  const nlohmann::json schema = nlohmann::json::parse(file);
  std::set<std::string> reasons;
  // Found wherever the schema spells the enum out (one place today).
  auto walk = [&reasons](const nlohmann::json& value, const auto& self) -> void {
    if (value.is_object()) {
      if (const auto reason = value.find("reason");
          reason != value.end() && reason->contains("enum"))
        for (const auto& word : (*reason)["enum"]) reasons.insert(word.get<std::string>());
      for (const auto& [key, child] : value.items()) self(child, self);
    } else if (value.is_array()) {
      for (const auto& child : value) self(child, self);
    }
  };
  walk(schema, walk);
  return reasons;
}

TEST_CASE("every outcome code has its word, the one the result schema allows", "[api]") {
  const std::set<std::string> allowed = schemaReasons();
  REQUIRE_FALSE(allowed.empty());
  for (TargetFailure failure :
       {TargetFailure::kUnreachable, TargetFailure::kBlockedByFixed,
        TargetFailure::kBlockedByUnremovable, TargetFailure::kLoop, TargetFailure::kNoTransport,
        TargetFailure::kNoFreeArm, TargetFailure::kNoFreePlace, TargetFailure::kTimeLimit}) {
    INFO(api::reasonName(failure));
    CHECK(allowed.count(api::reasonName(failure)) == 1);
  }
  for (ExecutionFailure failure : {ExecutionFailure::kNoTransport, ExecutionFailure::kNoRetreat,
                                   ExecutionFailure::kArmConflict, ExecutionFailure::kNoFreeArm,
                                   ExecutionFailure::kTimeLimit}) {
    INFO(api::reasonName(failure));
    CHECK(allowed.count(api::reasonName(failure)) == 1);
  }
  // Violation kinds: one word each, none shared.
  std::set<std::string> kinds;
  for (int k = 0; k <= static_cast<int>(ViolationKind::kWrongPlace); ++k)
    kinds.insert(api::violationKindName(static_cast<ViolationKind>(k)));
  CHECK(kinds.size() == static_cast<std::size_t>(ViolationKind::kWrongPlace) + 1);
  CHECK(kinds.count("unknown") == 0);
}

}  // namespace
}  // namespace reachgraph
