#include "planning/robot/robot_digest.h"

#include "planning/detail/digest_builder.h"

namespace reachgraph {

Digest256 robotDigest(const RobotModel& model) {
  detail::DigestBuilder hash;
  hash.add(model.urdf);
  hash.add(model.base_link);
  hash.add(model.tip_link);
  for (const ChainJoint& joint : model.chain.joints()) {
    hash.add(joint.type == JointType::kRevolute ? 0.0 : 1.0);
    hash.add(joint.X_PJ);
    hash.add(joint.axis.data(), 3 * sizeof(double));
    hash.add(joint.lower);
    hash.add(joint.upper);
  }
  hash.add(model.chain.tipOffset());
  hash.add(static_cast<std::uint64_t>(model.bodies.size()));
  for (const CollisionBody& body : model.bodies) {
    hash.add(static_cast<double>(body.frame));
    hash.add(body.X_FS);
    hash.add(body.shape);
  }
  hash.add(static_cast<std::uint64_t>(model.allowed_pairs.size()));
  for (const auto& [a, b] : model.allowed_pairs) {
    hash.add(static_cast<double>(a));
    hash.add(static_cast<double>(b));
  }
  return hash.value();
}

}  // namespace reachgraph
