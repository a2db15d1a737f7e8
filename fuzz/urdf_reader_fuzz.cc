// The robot reader over URDF text (urdfdom and our chain building): any
// text gives a model or a RobotModelError. The chain ends are those of the
// UR5 so that a mutated built-in URDF gets past the first checks.
#include <cstddef>
#include <cstdint>
#include <string>

#include "planning/robot/robot_model.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  reachgraph::RobotDescription description;
  description.name = "fuzz";
  description.urdf.assign(reinterpret_cast<const char*>(data), size);
  description.base_link = "base_link";
  description.tip_link = "tcp";
  description.home = Eigen::VectorXd::Zero(6);
  try {
    const reachgraph::RobotModel model = reachgraph::loadRobotModel(description);
    (void)model;
  } catch (const reachgraph::RobotModelError&) {
  }
  return 0;
}
