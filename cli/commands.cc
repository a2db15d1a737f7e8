#include "cli/commands.h"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "api/cell_writer.h"
#include "api/json_text.h"
#include "api/outcome_names.h"
#include "api/reachability_writer.h"
#include "api/request_error.h"
#include "api/request_reader.h"
#include "api/result_reader.h"
#include "api/result_writer.h"
#include "api/strict_json.h"
#include "api/urscript_writer.h"
#include "planning/plan_solver.h"
#include "planning/reach/reachability.h"
#include "planning/robot/builtin_cells.h"
#include "planning/verify/plan_checker.h"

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
    out << api::jsonText(api::cellsJson(), 2) << "\n";
    return kExitOk;
  }
  const auto cell = builtinCell(name);
  if (!cell) {
    err << "reachgraph cells: no built-in cell named '" << name << "'\n";
    return kExitBadRequest;
  }
  out << api::jsonText(api::cellJson(*cell, with_urdf), 2) << "\n";
  return kExitOk;
}

namespace {

// Reads the request of `command`; on a bad one prints the problem document
// on `out` and a line on `err`, and gives nullopt. Warnings go to `err`.
std::optional<api::ReadRequest> readRequest(const char* command, const std::string& path,
                                            std::ostream& out, std::ostream& err) {
  api::ReadRequest read;
  try {
    read = api::parsePlanRequest(readInput(path));
  } catch (const api::RequestError& error) {
    out << api::jsonText(api::problemJson(error), 2) << "\n";
    err << "reachgraph " << command << ": " << path << ": " << error.what() << "\n";
    return std::nullopt;
  }
  for (const auto& warning : read.warnings)
    err << "warning: " << warning.pointer << ": " << warning.message << "\n";
  return read;
}

}  // namespace

int runCheck(const std::string& path, std::ostream& out, std::ostream& err) {
  const auto read = readRequest("check", path, out, err);
  if (!read) return kExitBadRequest;
  out << api::jsonText(api::reachabilityJson(checkReachability(read->request)), 2) << "\n";
  return kExitOk;
}

int runPlan(const std::string& path, const PlanCommandOptions& options, std::ostream& out,
            std::ostream& err) {
  auto read = readRequest("plan", path, out, err);
  if (!read) return kExitBadRequest;
  PlanRequest& request = read->request;
  if (options.planner == "rrt_connect") request.options.planner = PlannerKind::kRrtConnect;
  if (options.planner == "min_removal") request.options.planner = PlannerKind::kMinRemoval;
  if (options.seed >= 0) request.options.seed = static_cast<std::uint64_t>(options.seed);
  const PlanResult result = solvePlan(request, Termination::after(request.options.time_limit_s));
  if (options.stages) {
    for (std::size_t s = 0; s < static_cast<std::size_t>(Stage::kCount); ++s) {
      const auto stage = static_cast<Stage>(s);
      char line[64];
      std::snprintf(line, sizeof line, "%-16s %8.3f s\n", stageName(stage), result.stages[stage]);
      err << line;
    }
  }
  if (result.timed_out) {
    err << "reachgraph plan: the time limit of " << request.options.time_limit_s << " s ran out\n";
    return kExitInternal;
  }
  const nlohmann::json document = api::resultJson(request, result);
  if (!options.urscript.empty()) {
    api::UrscriptOptions urscript;
    urscript.sync = options.sync == "none" ? api::UrscriptSync::kNone : api::UrscriptSync::kIo;
    urscript.sync_output = options.sync_output;
    urscript.sync_input = options.sync_input;
    std::optional<std::string> program;
    try {
      program = api::urscriptProgram(document, options.urscript, urscript);
    } catch (const api::NotAUniversalRobot& e) {
      err << "reachgraph plan: " << e.what() << "\n";
      return kExitBadRequest;
    }
    if (!program) {
      err << "reachgraph plan: the cell has no robot named '" << options.urscript << "'\n";
      return kExitBadRequest;
    }
    if (!result.executable())
      err << "reachgraph plan: the plan is not solved; the program does nothing\n";
    else if (!result.solved())
      err << "reachgraph plan: a partial plan: some targets are not reached\n";
    out << *program;
    return kExitOk;
  }
  if (options.format == "dot")
    out << api::graphDot(document["graph"]);
  else if (options.format == "csv")
    out << api::sequenceCsv(document);
  else
    out << api::jsonText(document, 2) << "\n";
  return kExitOk;
}

int runVerify(const std::string& request_path, const std::string& result_path, std::ostream& out,
              std::ostream& err) {
  const auto read = readRequest("verify", request_path, out, err);
  if (!read) return kExitBadRequest;
  ExecutablePlan plan;
  PlanCheckOptions options;
  try {
    nlohmann::json result = api::parseStrictJson(readInput(result_path));
    // A job document from the service holds its result.
    if (result.is_object() && !result.contains("sequence") && result.contains("result"))
      result = result["result"];
    plan = api::readExecutablePlan(result, read->request);
    // A partial plan answers for the targets it does not list as unsolved.
    std::set<std::string> unsolved;
    if (result.is_object() && result.contains("unsolved") && result["unsolved"].is_array())
      for (const auto& entry : result["unsolved"])
        if (entry.is_object() && entry.contains("object") && entry["object"].is_string())
          unsolved.insert(entry["object"].get<std::string>());
    for (const Target& target : read->request.targets)
      if (!unsolved.count(target.object)) options.held_targets.push_back(target.object);
    if (options.held_targets.empty()) {
      err << "reachgraph verify: " << result_path << ": the result reaches no target\n";
      out << "FAILED: no target reached\n";
      return kExitViolations;
    }
  } catch (const api::RequestError& error) {
    out << api::jsonText(api::problemJson(error), 2) << "\n";
    err << "reachgraph verify: " << result_path << ": " << error.what() << "\n";
    return kExitBadRequest;
  }
  const PlanCheckReport report = checkPlan(read->request, plan, options);
  for (const PlanViolation& v : report.violations) {
    out << (v.step > 0 ? "step " + std::to_string(v.step) : std::string("plan"))
        << (v.robot.empty() ? "" : " " + v.robot) << " t=" << v.t << " s";
    if (v.until > v.t) out << " to " << v.until << " s";
    out << ": " << api::violationKindName(v.kind) << ": " << v.message;
    if (!v.objects.empty()) {
      out << " (";
      for (std::size_t i = 0; i < v.objects.size(); ++i) out << (i ? ", " : "") << v.objects[i];
      out << ")";
    }
    out << "\n";
  }
  out << (report.ok() ? "ok" : "FAILED") << ": " << plan.steps.size() << " steps, "
      << plan.duration() << " s, " << report.collision_checks << " collision checks, "
      << report.violations.size() << " violations\n";
  return report.ok() ? kExitOk : kExitViolations;
}

}  // namespace reachgraph::cli
