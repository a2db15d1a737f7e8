#include "planning/kinematics/arm_kinematics.h"

#include <limits>

#include "planning/kinematics/newton_steps.h"

#include <Eigen/Geometry>

namespace reachgraph {

namespace {

// Joint interpolation between two IK solutions moves the tip off the straight
// line only slightly over a 10 cm approach; split where it strays further.
constexpr double kLineTolerance = 0.001;   // m
constexpr double kAngleTolerance = 0.005;  // rad
constexpr double kSameBranchJump = 0.5;    // rad: a larger jump is another IK branch
constexpr int kMaxDepth = 6;
constexpr int kNewtonSteps = 4;
constexpr double kOnLinePrecision = 1e-10;  // pose error norm (m and rad) a waypoint must reach

void addPose(const Pose& X, KinematicsMemory::Key* key) {
  const Eigen::Matrix<double, 3, 4> numbers = X.matrix().topRows<3>();
  key->insert(key->end(), numbers.data(), numbers.data() + numbers.size());
}

void addConfiguration(const Eigen::VectorXd& q, KinematicsMemory::Key* key) {
  key->push_back(static_cast<double>(q.size()));
  key->insert(key->end(), q.data(), q.data() + q.size());
}

// The arm's full description as the answers depend on it: every joint's
// kind, frame, axis and limits, the tip's offset, and the solver's options.
std::vector<double> armDescription(const KinematicChain& chain, const IkOptions& options) {
  std::vector<double> description;
  for (const ChainJoint& joint : chain.joints()) {
    description.push_back(joint.type == JointType::kRevolute ? 0.0 : 1.0);
    addPose(joint.X_PJ, &description);
    description.insert(description.end(), joint.axis.data(), joint.axis.data() + 3);
    description.push_back(joint.lower);
    description.push_back(joint.upper);
  }
  addPose(chain.tipOffset(), &description);
  description.push_back(options.position_tolerance);
  description.push_back(options.rotation_tolerance);
  description.push_back(options.restarts);
  description.push_back(options.max_iterations);
  description.push_back(options.seed);
  description.push_back(options.all_turns ? 1.0 : 0.0);
  return description;
}

Pose interpolate(const Pose& a, const Pose& b, double t) {
  Pose out = Pose::Identity();
  out.translation() = a.translation() + t * (b.translation() - a.translation());
  out.linear() =
      Eigen::Quaterniond(a.linear()).slerp(t, Eigen::Quaterniond(b.linear())).toRotationMatrix();
  return out;
}

const Eigen::VectorXd* nearest(const std::vector<Eigen::VectorXd>& solutions,
                               const Eigen::VectorXd& q) {
  const Eigen::VectorXd* best = nullptr;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const auto& s : solutions) {
    const double distance = (s - q).cwiseAbs().maxCoeff();
    if (distance < best_distance) best_distance = distance, best = &s;
  }
  return best_distance <= kSameBranchJump ? best : nullptr;
}

// Newton steps from the seed land on its branch at a fraction of a
// closed-form solve, which is the fallback.
std::optional<Eigen::VectorXd> solveOnBranchNow(const KinematicChain& chain,
                                                const InverseKinematics& solver, const Pose& X_BT,
                                                const Eigen::VectorXd& seed) {
  Eigen::VectorXd q = seed;
  if (newtonSteps(chain, X_BT, kNewtonSteps, &q) <= kOnLinePrecision && chain.withinLimits(q) &&
      (q - seed).cwiseAbs().maxCoeff() <= kSameBranchJump)
    return q;
  const std::vector<Eigen::VectorXd> solutions = solver.solve(X_BT);
  const Eigen::VectorXd* solution = nearest(solutions, seed);
  if (!solution) return std::nullopt;
  return *solution;
}

// Appends waypoints after qa up to and including qb so the tip follows the
// line X_a -> X_b. False when the line leaves the IK branch.
bool straightLineNow(const KinematicChain& chain, const InverseKinematics& solver,
                     const Eigen::VectorXd& qa, const Pose& X_a, const Eigen::VectorXd& qb,
                     const Pose& X_b, int depth, std::vector<Eigen::VectorXd>* out) {
  const Eigen::VectorXd qm = 0.5 * (qa + qb);
  const Pose X_m = interpolate(X_a, X_b, 0.5);
  const Pose X_reached = chain.tipPose(qm);
  if (translationDistance(X_m, X_reached) <= kLineTolerance &&
      rotationDistance(X_m, X_reached) <= kAngleTolerance) {
    out->push_back(qb);
    return true;
  }
  if (depth >= kMaxDepth) return false;
  const std::optional<Eigen::VectorXd> on_line = solveOnBranchNow(chain, solver, X_m, qm);
  if (!on_line) return false;
  const Eigen::VectorXd& q_line = *on_line;
  return straightLineNow(chain, solver, qa, X_a, q_line, X_m, depth + 1, out) &&
         straightLineNow(chain, solver, q_line, X_m, qb, X_b, depth + 1, out);
}

}  // namespace

ArmKinematics::ArmKinematics(const KinematicChain& chain, const IkOptions& options,
                             KinematicsMemory* memory)
    : chain_(chain), solver_(makeInverseKinematics(chain, options)), memory_(memory) {
  if (memory_) arm_id_ = memory_->armId(armDescription(chain, options));
}

KinematicsMemory::Key ArmKinematics::key(Question question) const {
  KinematicsMemory::Key key;
  key.reserve(64);
  key.push_back(arm_id_);
  key.push_back(static_cast<double>(question));
  return key;
}

std::vector<Eigen::VectorXd> ArmKinematics::solve(const Pose& X_BT) const {
  if (!memory_) return solver_->solve(X_BT);
  KinematicsMemory::Key asked = key(Question::kSolve);
  addPose(X_BT, &asked);
  if (std::optional<KinematicsMemory::Answer> known = memory_->find(asked))
    return std::move(**known);
  std::vector<Eigen::VectorXd> solutions = solver_->solve(X_BT);
  memory_->insert(std::move(asked), solutions);
  return solutions;
}

std::optional<Eigen::VectorXd> ArmKinematics::solveOnBranch(const Pose& X_BT,
                                                            const Eigen::VectorXd& seed) const {
  if (!memory_) return solveOnBranchNow(chain_, *solver_, X_BT, seed);
  KinematicsMemory::Key asked = key(Question::kOnBranch);
  addPose(X_BT, &asked);
  addConfiguration(seed, &asked);
  if (std::optional<KinematicsMemory::Answer> known = memory_->find(asked)) {
    if (!*known) return std::nullopt;
    return std::move((**known).front());
  }
  std::optional<Eigen::VectorXd> q = solveOnBranchNow(chain_, *solver_, X_BT, seed);
  memory_->insert(std::move(asked),
                  q ? KinematicsMemory::Answer(std::vector<Eigen::VectorXd>{*q}) : std::nullopt);
  return q;
}

std::optional<std::vector<Eigen::VectorXd>> ArmKinematics::straightLine(const Eigen::VectorXd& qa,
                                                                        const Pose& X_a,
                                                                        const Eigen::VectorXd& qb,
                                                                        const Pose& X_b) const {
  KinematicsMemory::Key asked;
  if (memory_) {
    asked = key(Question::kLine);
    addConfiguration(qa, &asked);
    addPose(X_a, &asked);
    addConfiguration(qb, &asked);
    addPose(X_b, &asked);
    if (std::optional<KinematicsMemory::Answer> known = memory_->find(asked))
      return std::move(*known);
  }
  std::optional<std::vector<Eigen::VectorXd>> path = std::vector<Eigen::VectorXd>{qa};
  if (!straightLineNow(chain_, *solver_, qa, X_a, qb, X_b, 0, &*path)) path.reset();
  if (memory_) memory_->insert(std::move(asked), path);
  return path;
}

std::optional<std::vector<Eigen::VectorXd>> ArmKinematics::straightMove(
    const Eigen::VectorXd& q, const Pose& X_B, const Eigen::Vector3d& offset_B) const {
  Pose X_BMoved = X_B;
  X_BMoved.translation() += offset_B;
  const std::optional<Eigen::VectorXd> q_moved = solveOnBranch(X_BMoved, q);
  if (!q_moved) return std::nullopt;
  return straightLine(q, X_B, *q_moved, X_BMoved);
}

}  // namespace reachgraph
