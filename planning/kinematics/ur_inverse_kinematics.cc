#include "planning/kinematics/ur_inverse_kinematics.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <stdexcept>

#include "planning/kinematics/newton_steps.h"

#include <Eigen/Dense>

namespace reachgraph {

namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Angles = std::array<double, 6>;

constexpr double kTwoPi = 2.0 * M_PI;
// The UR twists pi/2, 0, 0, pi/2, -pi/2, 0 as exact cosines and sines.
constexpr Angles kCosAlpha = {{0, 1, 1, 0, 0, 1}};
constexpr Angles kSinAlpha = {{1, 0, 0, 1, -1, 0}};
// The structure tests only choose the model; the FK comparison decides, so
// they can be loose.
constexpr double kAxisTolerance = 1e-6;
constexpr double kLineTolerance = 1e-6;
constexpr double kMinLinkLength = 1e-6;
// The derived model must match the chain's FK this closely to be trusted.
constexpr double kModelTolerance = 1e-9;
constexpr int kModelChecks = 50;
// acos arguments this far past +-1 are rounding at a boundary (a stretched
// elbow, a wrist at theta5 = 0): clamp them; the final FK check decides.
constexpr double kClampSlack = 1e-7;
// Below this |sin theta5| axes 4 and 6 line up and theta6 is free; below the
// second, a theta6 that leaves the elbow out of reach is rounding, and is
// replaced by a reachable one.
constexpr double kWristSingular = 1e-12;
constexpr double kNearWristSingular = 1e-6;
constexpr double kDuplicateTolerance = 1e-9;
constexpr double kLimitTolerance = 1e-9;
constexpr int kMaxTurns = 2;  // copies up to this many turns either way
constexpr int kPolishSteps = 3;
constexpr double kPolishDamping = 1e-6;
constexpr double kPolishThreshold = 1e-13;

struct Line {
  Eigen::Vector3d point;
  Eigen::Vector3d direction;  // unit
};

double wrapAngle(double angle) {
  double wrapped = std::remainder(angle, kTwoPi);
  if (wrapped <= -M_PI) wrapped += kTwoPi;
  return wrapped;
}

// The angle that turns `from` onto `to` about `axis` (all perpendicular to it).
double angleAbout(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                  const Eigen::Vector3d& axis) {
  return std::atan2(axis.dot(from.cross(to)), from.dot(to));
}

// Where two non-parallel lines meet; nullopt when they pass each other.
std::optional<Eigen::Vector3d> intersection(const Line& l1, const Line& l2) {
  const Eigen::Vector3d w = l1.point - l2.point;
  const double b = l1.direction.dot(l2.direction);
  const double denominator = 1.0 - b * b;
  if (denominator < 1e-12) return std::nullopt;
  const double d = l1.direction.dot(w);
  const double e = l2.direction.dot(w);
  const Eigen::Vector3d p1 = l1.point + ((b * e - d) / denominator) * l1.direction;
  const Eigen::Vector3d p2 = l2.point + ((e - b * d) / denominator) * l2.direction;
  if ((p1 - p2).norm() > kLineTolerance) return std::nullopt;
  return 0.5 * (p1 + p2);
}

// Rz(theta) Tz(d) Tx(a) Rx(alpha): DH link i's frame in link i-1's frame.
Pose dhLink(const UrDhParameters& dh, int i, double theta) {
  const Angles d = {{dh.d1, 0, 0, dh.d4, dh.d5, dh.d6}};
  const Angles a = {{0, dh.a2, dh.a3, 0, 0, 0}};
  const double ct = std::cos(theta);
  const double st = std::sin(theta);
  const double ca = kCosAlpha[i];
  const double sa = kSinAlpha[i];
  Pose X = Pose::Identity();
  X.linear() << ct, -st * ca, st * sa, st, ct * ca, -ct * sa, 0, sa, ca;
  X.translation() << a[i] * ct, a[i] * st, d[i];
  return X;
}

Pose dhFlange(const UrDhParameters& dh, const Angles& theta) {
  Pose X_06 = Pose::Identity();
  for (int i = 0; i < 6; ++i) X_06 = X_06 * dhLink(dh, i, theta[i]);
  return X_06;
}

Pose frameFrom(const Eigen::Vector3d& origin, const Eigen::Vector3d& x, const Eigen::Vector3d& z) {
  Pose X = Pose::Identity();
  X.linear().col(0) = x;
  X.linear().col(1) = z.cross(x);
  X.linear().col(2) = z;
  X.translation() = origin;
  return X;
}

// The UR DH frames from the chain's joint axes at q = 0, or nullopt when the
// axes do not have the UR structure. Conventions that are free in DH are
// picked so the classic ur_description layout gives the published table:
// frame 0 level with the base origin and x0 = x1 at q = 0, x2 and x3 facing
// x1 (so a2, a3 may be negative), x6 = x5 at q = 0.
std::optional<UrDhParameters> deriveParameters(const KinematicChain& chain) {
  std::vector<Pose> X_BF;
  chain.framePoses(Eigen::VectorXd::Zero(6), &X_BF);
  std::array<Line, 6> axes;
  for (int i = 0; i < 6; ++i) {
    const ChainJoint& joint = chain.joints()[i];
    const Pose X_BJ = X_BF[i] * joint.X_PJ;
    axes[i] = {X_BJ.translation(), (X_BJ.linear() * joint.axis).normalized()};
  }
  const auto perpendicular = [](const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
    return std::abs(u.dot(v)) < kAxisTolerance;
  };
  const auto parallel = [](const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
    return u.cross(v).norm() < kAxisTolerance;
  };
  const Eigen::Vector3d& z0 = axes[0].direction;
  const Eigen::Vector3d& z1 = axes[1].direction;
  const Eigen::Vector3d& z4 = axes[4].direction;
  const Eigen::Vector3d& z5 = axes[5].direction;
  if (!perpendicular(z0, z1) || !parallel(z1, axes[2].direction) ||
      !parallel(z1, axes[3].direction) || !perpendicular(z1, z4) || !perpendicular(z4, z5)) {
    return std::nullopt;
  }
  const std::optional<Eigen::Vector3d> O1 = intersection(axes[0], axes[1]);
  const std::optional<Eigen::Vector3d> O4 = intersection(axes[3], axes[4]);
  const std::optional<Eigen::Vector3d> O5 = intersection(axes[4], axes[5]);
  if (!O1 || !O4 || !O5) return std::nullopt;

  UrDhParameters dh;
  dh.sign[2] = axes[2].direction.dot(z1) > 0 ? 1.0 : -1.0;
  dh.sign[3] = axes[3].direction.dot(z1) > 0 ? 1.0 : -1.0;

  const Eigen::Vector3d x1 = z0.cross(z1).normalized();
  const Eigen::Vector3d P0 = axes[0].point - axes[0].point.dot(z0) * z0;
  dh.X_B0 = frameFrom(P0, x1, z0);
  dh.d1 = (*O1 - P0).dot(z0);

  // Axes 2, 3 and 4 pierce the arm's plane (through O1, normal z1) at points.
  const auto inArmPlane = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector3d(p - (p - *O1).dot(z1) * z1);
  };
  const Eigen::Vector3d F3 = inArmPlane(axes[2].point);
  const Eigen::Vector3d F4 = inArmPlane(axes[3].point);
  Eigen::Vector3d x2 = F3 - *O1;
  Eigen::Vector3d x3 = F4 - F3;
  dh.a2 = x2.norm();
  dh.a3 = x3.norm();
  if (dh.a2 < kMinLinkLength || dh.a3 < kMinLinkLength) return std::nullopt;
  x2 /= dh.a2;
  x3 /= dh.a3;
  if (x2.dot(x1) < 0) {
    x2 = -x2;
    dh.a2 = -dh.a2;
  }
  if (x3.dot(x2) < 0) {
    x3 = -x3;
    dh.a3 = -dh.a3;
  }
  dh.d4 = (*O4 - *O1).dot(z1);
  const Eigen::Vector3d x4 = z1.cross(z4).normalized();
  dh.d5 = (*O5 - *O4).dot(z4);
  const Eigen::Vector3d x5 = z5.cross(z4).normalized();

  // Frame 6 sits on axis 6 level with the tip; the closed form divides by d6,
  // so a tip level with the wrist centre gets an arbitrary nonzero d6.
  const Pose X_BT = X_BF[6] * chain.tipOffset();
  dh.d6 = (X_BT.translation() - *O5).dot(z5);
  if (std::abs(dh.d6) < 1e-3) dh.d6 = 0.1;

  dh.offset[1] = angleAbout(x1, x2, z1);
  dh.offset[2] = angleAbout(x2, x3, z1);
  dh.offset[3] = angleAbout(x3, x4, z1);
  dh.offset[4] = angleAbout(x4, x5, z4);
  dh.X_6T = (dh.X_B0 * dhFlange(dh, dh.offset)).inverse() * X_BT;
  return dh;
}

bool modelMatchesChain(const UrDhParameters& dh, const KinematicChain& chain) {
  std::mt19937_64 rng(0x75725f6d6f64656cULL);
  Eigen::VectorXd q(6);
  for (int sample = 0; sample < kModelChecks; ++sample) {
    for (int i = 0; i < 6; ++i) {
      q[i] = (-1.0 + 2.0 * static_cast<double>(rng() >> 11) * 0x1.0p-53) * M_PI;
    }
    const Pose X_BT_chain = chain.tipPose(q);
    const Pose X_BT_model = urDhTipPose(dh, q);
    if (!(translationDistance(X_BT_chain, X_BT_model) <= kModelTolerance) ||
        !(rotationDistance(X_BT_chain, X_BT_model) <= kModelTolerance)) {
      return false;
    }
  }
  return true;
}

double clampUnit(double value) {
  return std::clamp(value, -1.0, 1.0);
}

// cos(theta3) of the planar arm of joints 2 and 3 reaching frame 4 (X_14).
double elbowCosine(const UrDhParameters& dh, const Pose& X_14) {
  const double reach_squared = X_14.translation().head<2>().squaredNorm();
  return (reach_squared - dh.a2 * dh.a2 - dh.a3 * dh.a3) / (2.0 * dh.a2 * dh.a3);
}

// At theta5 = 0 or pi axes 4 and 6 are parallel but d5 apart: joints 2, 3, 4
// and 6 are a planar arm with one joint to spare, and theta6 swings axis 4 on a
// circle about axis 6, so the squared reach of joints 2-3 is
// A + P cos(theta6) + Q sin(theta6). The reference theta6 = 0 was out of
// reach: take the middle of the reachable arc nearest to it.
template <typename ToFrame4>
double reachableTheta6(const UrDhParameters& dh, const ToFrame4& toFrame4) {
  const auto reachSquared = [&](double theta6) {
    return toFrame4(theta6).translation().template head<2>().squaredNorm();
  };
  const double f0 = reachSquared(0.0);
  const double f1 = reachSquared(M_PI / 2);
  const double f2 = reachSquared(M_PI);
  const double A = 0.5 * (f0 + f2);
  const double P = 0.5 * (f0 - f2);
  const double Q = f1 - A;
  const double B = std::hypot(P, Q);
  if (B < 1e-15) return 0.0;
  const double beta = std::atan2(Q, P);
  const double shortest = std::abs(std::abs(dh.a2) - std::abs(dh.a3));
  const double longest = std::abs(dh.a2) + std::abs(dh.a3);
  const double cos_high = clampUnit((longest * longest - A) / B);
  const double cos_low = clampUnit((shortest * shortest - A) / B);
  if (cos_low > cos_high) return 0.0;  // out of reach for every theta6
  const double middle = 0.5 * (std::acos(cos_high) + std::acos(cos_low));
  const double first = wrapAngle(beta + middle);
  const double second = wrapAngle(beta - middle);
  return std::abs(first) <= std::abs(second) ? first : second;
}

// Hawkins' closed form in DH angles for the flange pose X_06 in DH frame 0.
std::vector<Angles> closedForm(const UrDhParameters& dh, const Pose& X_06) {
  std::vector<Angles> solutions;
  const Eigen::Matrix3d& R = X_06.linear();
  const Eigen::Vector3d p06 = X_06.translation();
  const Eigen::Vector3d p05 = p06 - dh.d6 * R.col(2);

  // The wrist centre is d4 from the arm's plane, whose normal is axis 2.
  std::vector<double> theta1s;
  const double r = std::hypot(p05.x(), p05.y());
  if (r < 1e-12) {
    if (std::abs(dh.d4) > 1e-12) return solutions;
    theta1s = {0.0, M_PI};  // on the base axis: any theta1 works; take a reference pair
  } else {
    const double ratio = dh.d4 / r;
    if (std::abs(ratio) > 1.0 + kClampSlack) return solutions;
    const double psi = std::atan2(p05.y(), p05.x());
    const double phi = std::acos(clampUnit(ratio));
    theta1s = {psi + phi + M_PI / 2, psi - phi + M_PI / 2};
  }

  for (const double theta1 : theta1s) {
    const double s1 = std::sin(theta1);
    const double c1 = std::cos(theta1);
    // Axis 2 seen from frame 6 is (s5 c6, -s5 s6, c5). Hawkins takes c5 from
    // the tip's height along axis 2, d4 + d6 c5, which is the same number for
    // this theta1; the atan2 keeps theta5 accurate near 0 and pi.
    const double vx = R(0, 0) * s1 - R(1, 0) * c1;
    const double vy = R(0, 1) * s1 - R(1, 1) * c1;
    const double vz = R(0, 2) * s1 - R(1, 2) * c1;
    const double s5_abs = std::hypot(vx, vy);
    const double theta5_abs = std::atan2(s5_abs, vz);
    for (const double theta5 : {theta5_abs, -theta5_abs}) {
      const double s5 = theta5 >= 0 ? s5_abs : -s5_abs;
      const auto toFrame4 = [&](double theta6) {
        return Pose(dhLink(dh, 0, theta1).inverse(Eigen::Isometry) * X_06 *
                    dhLink(dh, 5, theta6).inverse(Eigen::Isometry) *
                    dhLink(dh, 4, theta5).inverse(Eigen::Isometry));
      };
      const bool wrist_singular = s5_abs <= kWristSingular;
      double theta6 = wrist_singular ? 0.0 : std::atan2(-vy / s5, vx / s5);
      Pose X_14 = toFrame4(theta6);
      double c3 = elbowCosine(dh, X_14);
      if (std::abs(c3) > 1.0 + kClampSlack && std::abs(s5) < kNearWristSingular) {
        theta6 = reachableTheta6(dh, toFrame4);
        X_14 = toFrame4(theta6);
        c3 = elbowCosine(dh, X_14);
      }
      if (std::abs(c3) > 1.0 + kClampSlack) continue;
      // Joints 2 and 3 form a planar two-link arm reaching frame 3's origin.
      const double px = X_14.translation().x();
      const double py = X_14.translation().y();
      const double theta3_abs = std::acos(clampUnit(c3));
      const double theta234 = std::atan2(X_14.linear()(1, 0), X_14.linear()(0, 0));
      for (const double theta3 : {theta3_abs, -theta3_abs}) {
        const double theta2 = std::atan2(py, px) - std::atan2(dh.a3 * std::sin(theta3),
                                                              dh.a2 + dh.a3 * std::cos(theta3));
        const double theta4 = theta234 - theta2 - theta3;
        solutions.push_back({{theta1, theta2, theta3, theta4, theta5, theta6}});
      }
    }
  }
  return solutions;
}

// Calls visit(copy) for each copy of a joint value shifted by whole turns
// that the joint's limits allow, the most negative first.
template <class Visit>
void forEachTurn(const ChainJoint& joint, double value, Visit&& visit) {
  for (int turns = -kMaxTurns; turns <= kMaxTurns; ++turns) {
    const double copy = value + turns * kTwoPi;
    if (copy >= joint.lower - kLimitTolerance && copy <= joint.upper + kLimitTolerance) visit(copy);
  }
}

bool sameModuloTurns(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  for (int i = 0; i < a.size(); ++i) {
    if (std::abs(wrapAngle(a[i] - b[i])) > kDuplicateTolerance) return false;
  }
  return true;
}

}  // namespace

Pose urDhTipPose(const UrDhParameters& dh, const Eigen::VectorXd& q) {
  if (q.size() != 6) throw std::invalid_argument("a UR arm has 6 joint values");
  Angles theta;
  for (int i = 0; i < 6; ++i) theta[i] = dh.sign[i] * q[i] + dh.offset[i];
  return dh.X_B0 * dhFlange(dh, theta) * dh.X_6T;
}

std::unique_ptr<UrInverseKinematics> UrInverseKinematics::tryCreate(const KinematicChain& chain,
                                                                    const IkOptions& options) {
  if (!(options.position_tolerance > 0) || !(options.rotation_tolerance > 0)) {
    throw std::invalid_argument("IK tolerances must be positive");
  }
  if (chain.dof() != 6) return nullptr;
  for (const ChainJoint& joint : chain.joints()) {
    if (joint.type != JointType::kRevolute) return nullptr;
  }
  const std::optional<UrDhParameters> dh = deriveParameters(chain);
  if (!dh || !modelMatchesChain(*dh, chain)) return nullptr;
  return std::unique_ptr<UrInverseKinematics>(new UrInverseKinematics(chain, options, *dh));
}

UrInverseKinematics::UrInverseKinematics(const KinematicChain& chain, const IkOptions& options,
                                         const UrDhParameters& dh)
    : chain_(chain), options_(options), dh_(dh) {}

std::vector<Eigen::VectorXd> UrInverseKinematics::solve(const Pose& X_BT) const {
  const Pose X_06 = dh_.X_B0.inverse(Eigen::Isometry) * X_BT * dh_.X_6T.inverse(Eigen::Isometry);
  std::vector<Eigen::VectorXd> principal;
  for (const Angles& theta : closedForm(dh_, X_06)) {
    Eigen::VectorXd q(6);
    for (int i = 0; i < 6; ++i) q[i] = wrapAngle(dh_.sign[i] * (theta[i] - dh_.offset[i]));
    if (!q.allFinite()) continue;
    const double error = polish(X_BT, &q);
    for (int i = 0; i < 6; ++i) q[i] = wrapAngle(q[i]);
    // Whole turns change the pose by rounding only: an error well inside
    // the tolerances needs no second forward kinematics to confirm it.
    const double sure = 0.5 * std::min(options_.position_tolerance, options_.rotation_tolerance);
    if (!(error <= sure) && !reproduces(q, X_BT)) continue;
    const bool duplicate =
        std::any_of(principal.begin(), principal.end(),
                    [&](const Eigen::VectorXd& p) { return sameModuloTurns(p, q); });
    if (!duplicate) principal.push_back(q);
  }
  // Principal solutions differ modulo 2 pi, so their shifted copies are distinct too.
  std::vector<Eigen::VectorXd> solutions;
  for (const Eigen::VectorXd& q : principal) appendTurns(q, &solutions);
  return solutions;
}

bool UrInverseKinematics::reproduces(const Eigen::VectorXd& q, const Pose& X_BT) const {
  if (!q.allFinite()) return false;
  const Pose X_BT_reached = chain_.tipPose(q);
  return translationDistance(X_BT_reached, X_BT) <= options_.position_tolerance &&
         rotationDistance(X_BT_reached, X_BT) <= options_.rotation_tolerance;
}

// A few damped Newton steps on the chain itself: they remove what the closed
// form loses to rounding near singularities and any model residue.
double UrInverseKinematics::polish(const Pose& X_BT, Eigen::VectorXd* q) const {
  return newtonSteps(chain_, X_BT, kPolishSteps, q, kPolishDamping, kPolishThreshold);
}

void UrInverseKinematics::appendTurns(const Eigen::VectorXd& q,
                                      std::vector<Eigen::VectorXd>* solutions) const {
  if (!options_.all_turns) {
    // The copy nearest zero in each joint: the arm's "unwound" posture for
    // that branch. Every goal's IK asks this, so without the lists below.
    Eigen::VectorXd copy(6);
    for (int i = 0; i < 6; ++i) {
      bool found = false;
      forEachTurn(chain_.joints()[i], q[i], [&](double value) {
        if (!found || std::abs(value) < std::abs(copy[i])) copy[i] = value;  // the first of equals
        found = true;
      });
      if (!found) return;
    }
    solutions->push_back(copy);
    return;
  }
  std::array<std::vector<double>, 6> values;
  for (int i = 0; i < 6; ++i) {
    forEachTurn(chain_.joints()[i], q[i], [&](double value) { values[i].push_back(value); });
    if (values[i].empty()) return;
  }
  std::array<std::size_t, 6> index{};
  Eigen::VectorXd copy(6);
  while (true) {
    for (int i = 0; i < 6; ++i) copy[i] = values[i][index[i]];
    // Every joint is revolute (the chain was refused otherwise): a whole turn
    // reaches the pose q reaches, and forward kinematics would only say so.
    solutions->push_back(copy);
    int i = 5;
    while (i >= 0 && ++index[i] == values[i].size()) index[i--] = 0;
    if (i < 0) return;
  }
}

}  // namespace reachgraph
