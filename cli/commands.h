#pragma once

#include <iosfwd>
#include <string>

namespace reachgraph::cli {

/// Exit statuses shared by every command.
enum ExitStatus : int {
  kExitOk = 0,
  kExitInternal = 1,    ///< an internal failure or the time limit
  kExitBadRequest = 2,  ///< the request breaks the contract; the errors were printed
  kExitViolations = 3,  ///< `verify`: the plan would go wrong in the cell
};

/// `reachgraph cells [NAME] [--urdf]`: the built-in cells as JSON, or one
/// of them (with its robots' URDF text when `with_urdf`).
int runCells(const std::string& name, bool with_urdf, std::ostream& out, std::ostream& err);

/// `reachgraph check FILE`: reachability of each target by each arm.
int runCheck(const std::string& path, std::ostream& out, std::ostream& err);

/// `reachgraph plan FILE`: the task graph and sequence, as JSON or DOT.
/// `planner` and `seed` override the request's options when set.
struct PlanCommandOptions {
  std::string planner;  ///< "", "min_removal" or "rrt_connect"
  long long seed = -1;  ///< < 0: the request's
  std::string format = "json";
  std::string urscript;     ///< a robot's name: print its URScript program instead
  std::string sync = "io";  ///< the program's step handshake: "io" or "none" (open-loop)
  int sync_output = 0;      ///< with "io": the first of its two standard digital outputs
  int sync_input = 0;       ///< with "io": the first of its two standard digital inputs
  bool stages = false;      ///< also tell where the plan's time went, on standard error
};
int runPlan(const std::string& path, const PlanCommandOptions& options, std::ostream& out,
            std::ostream& err);

/// `reachgraph verify REQUEST RESULT`: replays the result's sequence over
/// the request's scene (checkPlan) and prints each violation with its step,
/// arm, time and objects, then a summary line. RESULT may be a result
/// document or a job document of the service that holds one.
int runVerify(const std::string& request_path, const std::string& result_path, std::ostream& out,
              std::ostream& err);

/// The bytes of a file, or of standard input for "-". Throws std::runtime_error.
std::string readInput(const std::string& path);

}  // namespace reachgraph::cli
