// The OpenAPI document the server serves (server/openapi_document.h): self-
// contained, so tools that do not know the JSON Schemas' `$id`s read it (every
// `$ref` a pointer into the document itself), with a server and one stable
// operationId per operation.
#include "server/openapi_document.h"

#include <map>
#include <regex>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "tests/server/route_client.h"  // last: it includes httplib.h

namespace reachgraph::server {
namespace {

using nlohmann::json;
using namespace routes;

const json& document() {
  static const json parsed = json::parse(openApiDocument());
  return parsed;
}

// Every `$ref` string under `node`, with the JSON pointer of where it is.
void collectRefs(const json& node, const json::json_pointer& at,
                 std::vector<std::pair<std::string, std::string>>& refs) {
  if (node.is_object()) {
    for (const auto& [key, value] : node.items()) {
      if (key == "$ref" && value.is_string())
        refs.emplace_back(at.to_string(), value.get<std::string>());
      collectRefs(value, at / key, refs);
    }
  } else if (node.is_array()) {
    for (std::size_t index = 0; index < node.size(); ++index)
      collectRefs(node[index], at / index, refs);
  }
}

const std::set<std::string> kMethods = {"get",     "put",  "post",  "delete",
                                        "options", "head", "patch", "trace"};

TEST_CASE("GET /v1/openapi.json serves openApiDocument(), every ref in it a pointer into it",
          "[server][openapi]") {
  TestServer dut;
  Client client(dut.port());
  const Answer answer = client.get("/v1/openapi.json");
  REQUIRE(answer.status == 200);
  CHECK(answer.body == openApiDocument());

  std::vector<std::pair<std::string, std::string>> refs;
  collectRefs(document(), json::json_pointer(), refs);
  CHECK(refs.size() > 50);
  for (const auto& [at, ref] : refs) {
    INFO(at << ": $ref " << ref);
    const bool local = ref.rfind("#/", 0) == 0;
    CHECK(local);
    if (local) CHECK(document().contains(json::json_pointer(ref.substr(1))));
  }
}

TEST_CASE(
    "openApiDocument: the schema files as components, their definitions components of their own, "
    "no schema ids",
    "[server][openapi]") {
  const json& schemas = document().at("components").at("schemas");
  for (const std::string name : {"Request", "Job", "Result", "Problem", "Pose", "Shape", "Object",
                                 "Robot", "Vector3", "Quaternion", "Id", "Action"}) {
    INFO(name);
    REQUIRE(schemas.contains(name));
    CHECK_FALSE(schemas.at(name).contains("$id"));
    CHECK_FALSE(schemas.at(name).contains("$defs"));
  }
  // What was urn:reachgraph:schema:result and #/$defs/object in the files.
  CHECK(schemas.at("Job").at("properties").at("result") ==
        json{{"$ref", "#/components/schemas/Result"}});
  CHECK(schemas.at("Job").at("properties").at("error") ==
        json{{"$ref", "#/components/schemas/Problem"}});
  CHECK(schemas.at("Request").at("properties").at("objects").at("items") ==
        json{{"$ref", "#/components/schemas/Object"}});
  CHECK(schemas.at("Pose").at("properties").at("position") ==
        json{{"$ref", "#/components/schemas/Vector3"}});
  // The file's own text is not the document's: the validators keep theirs.
  CHECK(schemas.at("Problem").at("properties").at("type").at("pattern") ==
        "^urn:reachgraph:problem:");
}

TEST_CASE("openApiDocument: a server, and each operation its own camelCase operationId",
          "[server][openapi]") {
  const json& servers = document().at("servers");
  REQUIRE(servers.is_array());
  REQUIRE_FALSE(servers.empty());
  CHECK(servers.at(0).at("url").is_string());

  // Clients are generated from these names: they change only on purpose.
  const std::map<std::pair<std::string, std::string>, std::string> expected = {
      {{"/v1/plans", "post"}, "submitPlan"},
      {{"/v1/plans", "get"}, "listPlans"},
      {{"/v1/plans/{id}", "get"}, "getPlan"},
      {{"/v1/plans/{id}", "delete"}, "cancelPlan"},
      {{"/v1/plans/{id}/graph", "get"}, "getPlanGraph"},
      {{"/v1/plans/{id}/sequence", "get"}, "getPlanSequence"},
      {{"/v1/plans/{id}/request", "get"}, "getPlanRequest"},
      {{"/v1/plans/{id}/urscript", "get"}, "getPlanUrscript"},
      {{"/v1/validate", "post"}, "validatePlan"},
      {{"/v1/cells", "get"}, "listCells"},
      {{"/v1/cells/{name}", "get"}, "getCell"},
      {{"/healthz", "get"}, "health"},
      {{"/readyz", "get"}, "ready"},
      {{"/metrics", "get"}, "metrics"},
      {{"/v1/openapi.json", "get"}, "getOpenApi"}};
  const std::regex camel_case("[a-z][A-Za-z0-9]*");
  std::map<std::pair<std::string, std::string>, std::string> found;
  std::set<std::string> ids;
  for (const auto& [path, item] : document().at("paths").items()) {
    for (const auto& [method, operation] : item.items()) {
      if (kMethods.count(method) == 0) continue;
      INFO(method << " " << path);
      REQUIRE(operation.contains("operationId"));
      const std::string id = operation.at("operationId");
      CHECK(std::regex_match(id, camel_case));
      CHECK(ids.insert(id).second);
      found[{path, method}] = id;
    }
  }
  CHECK(found.size() == expected.size());
  for (const auto& [operation, id] : expected) {
    INFO(operation.second << " " << operation.first);
    CHECK(found[operation] == id);
  }
}

}  // namespace
}  // namespace reachgraph::server
