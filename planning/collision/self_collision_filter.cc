#include "planning/collision/self_collision_filter.h"

#include <cmath>
#include <memory>
#include <mutex>

#include "planning/collision/detail/fcl_geometry.h"
#include "planning/robot/robot_digest.h"

#include <fcl/fcl.h>

namespace reachgraph {

namespace {

constexpr double kSmallestCell = 1e-3;  // rad: half-width below which a cell is not split again
constexpr int kQueryBudget =
    4000;  // collision queries per pair before giving up (the pair stays checked)
constexpr double kMargin = 1e-4;  // m: clearance kept beyond the motion bound

// A body's farthest point from its frame's origin.
double reachFromFrameOrigin(const fcl::CollisionGeometryd& geometry, const Pose& X_FS) {
  return (X_FS * geometry.aabb_center).norm() + geometry.aabb_radius;
}

// The shape grown by `by` in every direction, or a shape containing that:
// a box by its half-extents, a cylinder by its radius and both ends, a
// sphere by its radius. If the grown far body misses the near one, the two
// are more than `by` apart. (Collision tests answer this soundly; FCL's GJK
// distances can overestimate.)
Shape grown(const Shape& shape, double by) {
  if (const auto* box = std::get_if<Box>(&shape))
    return Box{box->size + Eigen::Vector3d::Constant(2.0 * by)};
  if (const auto* cylinder = std::get_if<Cylinder>(&shape))
    return Cylinder{cylinder->radius + by, cylinder->height + 2.0 * by};
  if (const auto* sphere = std::get_if<Sphere>(&shape)) return Sphere{sphere->radius + by};
  return shape;  // meshes are never certified
}

// Every joint value matters over one turn: q and q + 2 pi pose the arm alike,
// and a check may be asked of any q, within the limits or not.
constexpr double kRangeLower = -M_PI;
constexpr double kRangeUpper = M_PI;

class PairCertifier {
 public:
  PairCertifier(const RobotModel& model, int first, int second)
      : chain_(model.chain),
        near_(model.bodies[first]),
        far_(model.bodies[second]),
        near_geometry_(detail::makeFclGeometry(near_.shape)),
        far_geometry_(detail::makeFclGeometry(far_.shape)) {
    near_geometry_->computeLocalAABB();
    far_geometry_->computeLocalAABB();
    // The two joints between the frames: joint k moves frame k.
    first_joint_ = near_.frame;       // 0-based index of joint near_.frame + 1
    second_joint_ = near_.frame + 1;  // moves far_.frame
    const double reach = reachFromFrameOrigin(*far_geometry_, far_.X_FS);
    // A turn of the second joint moves the far body at most `reach` per
    // radian; a turn of the first, at most reach plus the offset between
    // the joints' frames.
    second_arm_ = reach;
    first_arm_ = reach + chain_.joints()[second_joint_].X_PJ.translation().norm();
  }

  bool certified() {
    struct Cell {
      double a0, a1, b0, b1;
    };
    std::vector<Cell> open = {{kRangeLower, kRangeUpper, kRangeLower, kRangeUpper}};
    int queries = 0;
    while (!open.empty()) {
      const Cell cell = open.back();
      open.pop_back();
      if (++queries > kQueryBudget) return false;
      const double ha = 0.5 * (cell.a1 - cell.a0), hb = 0.5 * (cell.b1 - cell.b0);
      // Clear of the far body grown by how far it can move within the cell:
      // clear at every joint value of the cell.
      const double reach = ha * first_arm_ + hb * second_arm_ + kMargin;
      if (!touchAt(cell.a0 + ha, cell.b0 + hb, reach)) continue;
      if (std::max(ha, hb) < kSmallestCell || touchAt(cell.a0 + ha, cell.b0 + hb, 0.0))
        return false;
      if (ha * first_arm_ >= hb * second_arm_) {
        open.push_back({cell.a0, cell.a0 + ha, cell.b0, cell.b1});
        open.push_back({cell.a0 + ha, cell.a1, cell.b0, cell.b1});
      } else {
        open.push_back({cell.a0, cell.a1, cell.b0, cell.b0 + hb});
        open.push_back({cell.a0, cell.a1, cell.b0 + hb, cell.b1});
      }
    }
    return true;
  }

 private:
  // Whether the near body touches the far one grown by `by`, with the two
  // joints at (qa, qb), in the near body's frame (the other joints do not
  // change it).
  bool touchAt(double qa, double qb, double by) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(chain_.dof());
    q[first_joint_] = qa;
    q[second_joint_] = qb;
    chain_.framePoses(q, &X_BF_);
    const Pose X_NF = X_BF_[near_.frame].inverse(Eigen::Isometry) * X_BF_[far_.frame];
    const fcl::CollisionObjectd near(near_geometry_, near_.X_FS);
    const fcl::CollisionObjectd far(detail::makeFclGeometry(grown(far_.shape, by)),
                                    X_NF * far_.X_FS);
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    return fcl::collide(&near, &far, request, result) > 0;
  }

  const KinematicChain& chain_;
  const CollisionBody& near_;
  const CollisionBody& far_;
  std::shared_ptr<fcl::CollisionGeometryd> near_geometry_, far_geometry_;
  int first_joint_ = 0, second_joint_ = 0;
  double first_arm_ = 0.0, second_arm_ = 0.0;
  std::vector<Pose> X_BF_;
};

}  // namespace

std::vector<std::pair<int, int>> pairsThatNeverTouch(const RobotModel& model) {
  std::vector<std::pair<int, int>> pairs;
  const auto& joints = model.chain.joints();
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    for (std::size_t j = 0; j < model.bodies.size(); ++j) {
      const CollisionBody& near = model.bodies[i];
      const CollisionBody& far = model.bodies[j];
      if (far.frame != near.frame + 2 || far.frame > model.chain.dof()) continue;
      if (joints[near.frame].type != JointType::kRevolute ||
          joints[near.frame + 1].type != JointType::kRevolute)
        continue;
      if (std::holds_alternative<Mesh>(near.shape) || std::holds_alternative<Mesh>(far.shape))
        continue;
      if (PairCertifier(model, static_cast<int>(i), static_cast<int>(j)).certified())
        pairs.emplace_back(std::min<int>(i, j), std::max<int>(i, j));
    }
  }
  return pairs;
}

SelfCollisionMemory::Pairs SelfCollisionMemory::pairsThatNeverTouch(const RobotModel& model) {
  const Digest256 digest = robotDigest(model);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (const Pairs* known = robots_.find(digest)) return *known;
  }
  // Proven outside the lock: a second thread asking for a new robot at the
  // same time proves it too, rather than every other robot waiting.
  Pairs pairs = reachgraph::pairsThatNeverTouch(model);
  std::lock_guard<std::mutex> lock(mutex_);
  robots_.insert(digest, pairs, 1);
  return pairs;
}

std::size_t SelfCollisionMemory::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return robots_.size();
}

}  // namespace reachgraph
