#include "planning/collision/self_collision_filter.h"

#include <cmath>
#include <map>
#include <memory>
#include <mutex>

#include <fcl/fcl.h>

#include "planning/collision/detail/fcl_geometry.h"
#include "planning/detail/fnv1a.h"

namespace reachgraph {

namespace {

constexpr double kTwoPi = 2.0 * M_PI;
constexpr double kSmallestCell = 1e-3;     // rad: half-width below which a cell is not split again
constexpr int kDistanceBudget = 4000;      // distance queries per pair before giving up (the pair stays checked)
constexpr double kMargin = 1e-4;           // m: clearance kept beyond the motion bound

// A body's farthest point from its frame's origin.
double reachFromFrameOrigin(const fcl::CollisionGeometryd& geometry, const Pose& X_FS) {
  return (X_FS * geometry.aabb_center).norm() + geometry.aabb_radius;
}

struct JointRange {
  double lower, upper;
};

// The range a joint's value matters over: one turn when it can make one.
JointRange effectiveRange(const ChainJoint& joint) {
  if (joint.upper - joint.lower >= kTwoPi) return {-M_PI, M_PI};
  return {joint.lower, joint.upper};
}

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
    const JointRange a = effectiveRange(chain_.joints()[first_joint_]);
    const JointRange b = effectiveRange(chain_.joints()[second_joint_]);
    struct Cell {
      double a0, a1, b0, b1;
    };
    std::vector<Cell> open = {{a.lower, a.upper, b.lower, b.upper}};
    int queries = 0;
    while (!open.empty()) {
      const Cell cell = open.back();
      open.pop_back();
      if (++queries > kDistanceBudget) return false;
      const double ha = 0.5 * (cell.a1 - cell.a0), hb = 0.5 * (cell.b1 - cell.b0);
      const double distance = distanceAt(cell.a0 + ha, cell.b0 + hb);
      if (distance <= 0.0) return false;  // they touch here
      if (distance > ha * first_arm_ + hb * second_arm_ + kMargin) continue;
      if (std::max(ha, hb) < kSmallestCell) return false;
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
  // Distance between the bodies with the two joints at (qa, qb), in the
  // near body's frame (the other joints do not change it).
  double distanceAt(double qa, double qb) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(chain_.dof());
    q[first_joint_] = qa;
    q[second_joint_] = qb;
    chain_.framePoses(q, &X_BF_);
    const Pose X_NF = X_BF_[near_.frame].inverse(Eigen::Isometry) * X_BF_[far_.frame];
    const fcl::CollisionObjectd near(near_geometry_, near_.X_FS);
    const fcl::CollisionObjectd far(far_geometry_, X_NF * far_.X_FS);
    fcl::DistanceRequestd request;
    fcl::DistanceResultd result;
    return fcl::distance(&near, &far, request, result);
  }

  const KinematicChain& chain_;
  const CollisionBody& near_;
  const CollisionBody& far_;
  std::shared_ptr<fcl::CollisionGeometryd> near_geometry_, far_geometry_;
  int first_joint_ = 0, second_joint_ = 0;
  double first_arm_ = 0.0, second_arm_ = 0.0;
  std::vector<Pose> X_BF_;
};

std::uint64_t robotDigest(const RobotModel& model) {
  detail::Fnv1a hash;
  hash.add(model.urdf);
  for (const ChainJoint& joint : model.chain.joints()) {
    hash.add(joint.X_PJ.matrix().data(), sizeof(double) * 16);
    hash.add(joint.axis.data(), sizeof(double) * 3);
    hash.add(&joint.lower, sizeof joint.lower);
    hash.add(&joint.upper, sizeof joint.upper);
  }
  for (const CollisionBody& body : model.bodies) {
    hash.add(&body.frame, sizeof body.frame);
    hash.add(body.X_FS.matrix().data(), sizeof(double) * 16);
    const Eigen::Vector3d extent = localHalfExtents(body.shape);
    hash.add(extent.data(), sizeof(double) * 3);
    hash.add(shapeTypeName(body.shape));
  }
  return hash.value();
}

}  // namespace

std::vector<std::pair<int, int>> pairsThatNeverTouch(const RobotModel& model) {
  std::vector<std::pair<int, int>> pairs;
  const auto& joints = model.chain.joints();
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    for (std::size_t j = 0; j < model.bodies.size(); ++j) {
      const CollisionBody& near = model.bodies[i];
      const CollisionBody& far = model.bodies[j];
      if (far.frame != near.frame + 2 || far.frame > model.chain.dof()) continue;
      if (joints[near.frame].type != JointType::kRevolute || joints[near.frame + 1].type != JointType::kRevolute)
        continue;
      if (std::holds_alternative<Mesh>(near.shape) || std::holds_alternative<Mesh>(far.shape)) continue;
      if (PairCertifier(model, static_cast<int>(i), static_cast<int>(j)).certified())
        pairs.emplace_back(std::min<int>(i, j), std::max<int>(i, j));
    }
  }
  return pairs;
}

const std::vector<std::pair<int, int>>& cachedPairsThatNeverTouch(const RobotModel& model) {
  static std::mutex mutex;
  static std::map<std::uint64_t, std::unique_ptr<std::vector<std::pair<int, int>>>> cache;
  const std::uint64_t digest = robotDigest(model);
  std::lock_guard<std::mutex> lock(mutex);
  if (cache.size() >= 64 && !cache.count(digest)) cache.clear();  // inline robots vary; keep it small
  auto& slot = cache[digest];
  if (!slot) slot = std::make_unique<std::vector<std::pair<int, int>>>(pairsThatNeverTouch(model));
  return *slot;
}

}  // namespace reachgraph
