#include "api/request_reader.h"

#include <set>
#include <string>

#include "api/detail/cell_reader.h"
#include "api/detail/geometry_reader.h"
#include "api/detail/read_context.h"
#include "api/detail/scene_reader.h"
#include "api/strict_json.h"

namespace reachgraph::api {

namespace {

using Json = nlohmann::json;

// The cell is read first, since the options and objects are checked against it; an inline
// cell's robots are built only after the options, which hold their disposal poses.
ReadRequest read(const Json& body, const ReadOptions& options) {
  detail::ReadContext context(options);
  detail::GeometryReader geometry_reader(context);
  detail::SceneReader scene_reader(context, geometry_reader);
  detail::CellReader cell_reader(context, geometry_reader, scene_reader);

  ReadRequest out;
  if (!body.is_object()) {
    context.error("", "must be an object (a plan request), not " + std::string(body.type_name()));
    context.fail();
  }
  context.onlyMembers(body, "", {"cell", "objects", "targets", "options"});

  detail::CellRead cell;
  if (const Json* value = context.required(body, "", "cell")) {
    cell = cell_reader.readCell(*value, "/cell");
  }

  std::set<std::string> disposal_keys;
  if (const Json* value = context.optional(body, "options")) {
    scene_reader.readOptions(*value, "/options", cell.robot_names, &out.request.options,
                             &disposal_keys);
  }
  if (cell.is_inline) cell_reader.buildInlineCell(&cell, out.request.options, disposal_keys);
  out.request.cell = cell.cell;

  detail::ObjectIds ids;
  bool all_ids_known = false;
  if (const Json* value = context.required(body, "", "objects")) {
    all_ids_known =
        scene_reader.readObjects(*value, "/objects", cell.fixed_ids, &ids, &out.request.objects);
  }
  if (const Json* value = context.required(body, "", "targets")) {
    scene_reader.readTargets(*value, "/targets", cell.fixed_ids, cell.robot_names, ids,
                             all_ids_known, &out.request.targets);
  }

  if (context.errorCount() > 0) context.fail();
  out.warnings = context.warnings();
  return out;
}

}  // namespace

ReadRequest readPlanRequest(const nlohmann::json& body, const ReadOptions& options) {
  try {
    return read(body, options);
  } catch (const MeshImporterBusy& busy) {
    throw RequestError(RequestError::Kind::kBusy, busy.what());
  }
}

ReadRequest parsePlanRequest(std::string_view text, const ReadOptions& options) {
  nlohmann::json body;
  try {
    body = parseStrictJson(text);
  } catch (const JsonSyntaxError& e) {
    throw RequestError(RequestError::Kind::kSyntax, e.what());
  }
  return readPlanRequest(body, options);
}

}  // namespace reachgraph::api
