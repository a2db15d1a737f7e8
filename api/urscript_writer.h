#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace reachgraph::api {

/// How the arm's gripper is driven; the defaults suit a gripper wired to
/// the tool's digital output 0 (closed when high).
struct UrscriptOptions {
  std::string grip = "set_tool_digital_out(0, True)";
  std::string release = "set_tool_digital_out(0, False)";
  double lookahead_time = 0.1;  ///< servoj's smoothing, s
  double gain = 300;            ///< servoj's proportional gain
};

/// One robot's part of a result document as a URScript program: its timed
/// points as `servoj` calls (each lasting the time to the next point), the
/// gripper closed at each grasp and opened at each release, and `sleep`s
/// wherever the arm waits (a start delay, the other arm's longer step, a
/// step it sits out), so that two programs started together stay in step
/// at every step boundary: the plan's times are whole 8 ms control cycles,
/// so the controller runs each servo and wait for exactly as long as
/// planned. (servoj's lookahead smooths the corners the plan passes
/// moving; the programs are open-loop in time: start them together.)
/// Comments name each step, action and segment.
/// nullopt when the document has no robot of that name.
std::optional<std::string> urscriptProgram(const nlohmann::json& result, const std::string& robot,
                                           const UrscriptOptions& options = {});

}  // namespace reachgraph::api
