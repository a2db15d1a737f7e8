#include "cli/commands.h"

#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "api/cell_writer.h"
#include "api/reachability_writer.h"
#include "api/request_error.h"
#include "api/request_reader.h"
#include "api/result_writer.h"
#include "planning/plan_solver.h"
#include "planning/reach/reachability.h"
#include "planning/robot/builtin_cells.h"

namespace reachgraph::cli {

std::string readInput(const std::string& path) {
  if (path == "-") {
    return std::string(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error("cannot open " + path);
  std::ostringstream bytes;
  bytes << file.rdbuf();
  return bytes.str();
}

int runCells(const std::string& name, bool with_urdf, std::ostream& out, std::ostream& err) {
  if (name.empty()) {
    out << api::cellsJson().dump(2) << "\n";
    return kExitOk;
  }
  const auto cell = builtinCell(name);
  if (!cell) {
    err << "reachgraph cells: no built-in cell named '" << name << "'\n";
    return kExitBadRequest;
  }
  out << api::cellJson(*cell, with_urdf).dump(2) << "\n";
  return kExitOk;
}

namespace {

// Reads the request of `command`; on a bad one prints the problem document
// on `out` and a line on `err`, and gives nullopt. Warnings go to `err`.
std::optional<api::ReadRequest> readRequest(const char* command, const std::string& path, std::ostream& out,
                                            std::ostream& err) {
  api::ReadRequest read;
  try {
    read = api::parsePlanRequest(readInput(path));
  } catch (const api::RequestError& error) {
    out << api::problemJson(error).dump(2) << "\n";
    err << "reachgraph " << command << ": " << path << ": " << error.what() << "\n";
    return std::nullopt;
  }
  for (const auto& warning : read.warnings) err << "warning: " << warning.pointer << ": " << warning.message << "\n";
  return read;
}

}  // namespace

int runCheck(const std::string& path, std::ostream& out, std::ostream& err) {
  const auto read = readRequest("check", path, out, err);
  if (!read) return kExitBadRequest;
  out << api::reachabilityJson(checkReachability(read->request)).dump(2) << "\n";
  return kExitOk;
}

int runPlan(const std::string& path, const PlanCommandOptions& options, std::ostream& out, std::ostream& err) {
  auto read = readRequest("plan", path, out, err);
  if (!read) return kExitBadRequest;
  PlanRequest& request = read->request;
  if (options.planner == "rrt_connect") request.options.planner = PlannerKind::kRrtConnect;
  if (options.planner == "min_removal") request.options.planner = PlannerKind::kMinRemoval;
  if (options.seed >= 0) request.options.seed = static_cast<std::uint64_t>(options.seed);
  const PlanResult result = solvePlan(request, Termination::after(request.options.time_limit_s));
  if (result.timed_out) {
    err << "reachgraph plan: the time limit of " << request.options.time_limit_s << " s ran out\n";
    return kExitInternal;
  }
  const nlohmann::json document = api::resultJson(request, result);
  if (options.format == "dot") out << api::graphDot(document["graph"]);
  else if (options.format == "csv") out << api::sequenceCsv(document);
  else out << document.dump(2) << "\n";
  return kExitOk;
}

}  // namespace reachgraph::cli
