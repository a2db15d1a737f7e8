#pragma once

#include <optional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace reachgraph::api {

/// How the two arms' programs keep in step (docs/urscript-sync.md).
enum class UrscriptSync {
  kIo,    ///< a handshake on standard digital I/O wired between the controllers
  kNone,  ///< none: open-loop in time, in step only when started in the same cycle
};

/// The highest first line of a handshake's pair: a controller's standard
/// digital inputs and outputs are 0-7.
constexpr int kUrscriptLastSyncLine = 6;

/// How the arm's gripper is driven and how its program keeps in step with
/// the other arm's; the defaults suit a gripper wired to the tool's digital
/// output 0 (closed when high) and the handshake on standard digital
/// outputs 0-1, wired to the other controller's standard digital inputs 0-1.
struct UrscriptOptions {
  std::string grip = "set_tool_digital_out(0, True)";
  std::string release = "set_tool_digital_out(0, False)";
  double lookahead_time = 0.1;  ///< servoj's smoothing, s
  double gain = 300;            ///< servoj's proportional gain
  UrscriptSync sync = UrscriptSync::kIo;
  int sync_output = 0;  ///< outputs N and N+1 show this arm's steps (with kIo), 0-6
  int sync_input = 0;   ///< inputs N and N+1 are wired to the other arm's outputs (with kIo), 0-6
};

/// The robot of a URScript program asked for is not a UR: its controller
/// runs no URScript. The message says which robot.
class NotAUniversalRobot : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One robot's part of a result document as a URScript program: its timed
/// points as `servoj` calls (each lasting the time to the next point), the
/// gripper closed at each grasp and opened at each release, and `sleep`s
/// wherever the arm waits (a start delay, the other arm's longer step, a
/// step it sits out): the plan's times are whole 8 ms control cycles, so
/// the controller runs each servo and wait for exactly as long as planned.
/// (servoj's lookahead smooths the corners the plan passes moving.)
/// With UrscriptSync::kIo the program also waits at its start and at the
/// end of every step until the other arm's program has got as far (a
/// handshake on standard digital I/O, docs/urscript-sync.md), so that no
/// arm starts a step before the other has finished the one before; with
/// kNone it is open-loop in time: start both programs together.
/// Comments name each step, action and segment.
/// nullopt when the document has no robot of that name; throws
/// std::invalid_argument for a sync line outside 0-6, and NotAUniversalRobot
/// for a robot the result says is not a UR (results from before results
/// said so are taken for UR arms: every robot then was timed for one).
std::optional<std::string> urscriptProgram(const nlohmann::json& result, const std::string& robot,
                                           const UrscriptOptions& options = {});

}  // namespace reachgraph::api
