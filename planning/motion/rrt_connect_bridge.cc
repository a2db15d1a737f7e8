#include "planning/motion/rrt_connect_bridge.h"

#include "planning/motion/path_checks.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace reachgraph {

namespace {

// A uniform sampler seeded by the request: OMPL's own samplers draw from a
// process-wide seed, which would make results depend on what ran before.
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed)
      : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

Eigen::VectorXd toVector(const ob::State* state, int dof) {
  return Eigen::Map<const Eigen::VectorXd>(state->as<ob::RealVectorStateSpace::StateType>()->values,
                                           dof);
}

// RRT-Connect on the problem until an exact solution or `max_checks` more
// validity checks (counted in `checks`) or `termination`.
std::optional<std::vector<Eigen::VectorXd>> solveExactly(const ob::SpaceInformationPtr& si,
                                                         const ob::ProblemDefinitionPtr& pdef,
                                                         const long& checks, long max_checks,
                                                         const Termination& termination) {
  og::RRTConnect planner(si);
  planner.setProblemDefinition(pdef);
  planner.setup();
  const long checks_before = checks;
  const ob::PlannerTerminationCondition ptc(
      [&] { return checks - checks_before > max_checks || termination.shouldStop(); });
  const ob::PlannerStatus status = planner.solve(ptc);
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution()) return std::nullopt;
  const auto& geometric = *pdef->getSolutionPath()->as<og::PathGeometric>();
  const int dof = static_cast<int>(si->getStateDimension());
  std::vector<Eigen::VectorXd> path;
  for (std::size_t i = 0; i < geometric.getStateCount(); ++i)
    path.push_back(toVector(geometric.getState(i), dof));
  return path;
}

}  // namespace

struct RrtConnectBridge::Impl {
  int dof = 0;
  std::shared_ptr<ob::RealVectorStateSpace> space;
  std::shared_ptr<ob::SpaceInformation> si;
};

RrtConnectBridge::RrtConnectBridge(const KinematicChain& chain, Validity valid, std::uint64_t seed)
    : impl_(std::make_unique<Impl>()) {
  // OMPL logs every solve at info level; a service logs its own way. Its
  // level is one global, and two arms' questions may make bridges at once:
  // set once, before either reads it.
  static const bool quiet = [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    return true;
  }();
  (void)quiet;
  impl_->dof = chain.dof();
  impl_->space = std::make_shared<ob::RealVectorStateSpace>(impl_->dof);
  ob::RealVectorBounds bounds(impl_->dof);
  for (int i = 0; i < impl_->dof; ++i) {
    bounds.setLow(i, chain.joints()[i].lower);
    bounds.setHigh(i, chain.joints()[i].upper);
  }
  impl_->space->setBounds(bounds);
  const auto sampler_seed = static_cast<std::uint32_t>(seed ^ (seed >> 32));
  impl_->space->setStateSamplerAllocator([sampler_seed](const ob::StateSpace* s) {
    return std::make_shared<SeededSampler>(s, sampler_seed);
  });
  impl_->si = std::make_shared<ob::SpaceInformation>(impl_->space);
  const int dof = impl_->dof;
  impl_->si->setStateValidityChecker([this, dof, valid = std::move(valid)](const ob::State* state) {
    ++checks_;
    return valid(toVector(state, dof));
  });
  // The L2 step bounds every joint's step too.
  impl_->si->setStateValidityCheckingResolution(kMotionResolution /
                                                impl_->space->getMaximumExtent());
  impl_->si->setup();
}

RrtConnectBridge::~RrtConnectBridge() = default;

std::optional<std::vector<Eigen::VectorXd>> RrtConnectBridge::connect(
    const Eigen::VectorXd& start, const Eigen::VectorXd& goal, long max_checks,
    const Termination& termination) {
  auto pdef = std::make_shared<ob::ProblemDefinition>(impl_->si);
  ob::ScopedState<> from(impl_->space), to(impl_->space);
  for (int i = 0; i < impl_->dof; ++i) from[i] = start[i], to[i] = goal[i];
  // OMPL waits (sleeping, checking nothing) for a valid goal to appear:
  // with a budget of checks that wait would last until `termination`.
  if (!impl_->si->isValid(from.get()) || !impl_->si->isValid(to.get())) return std::nullopt;
  pdef->setStartAndGoalStates(from, to);
  return solveExactly(impl_->si, pdef, checks_, max_checks, termination);
}

std::optional<RrtConnectBridge::Connection> RrtConnectBridge::connectToAny(
    const Eigen::VectorXd& start, const std::vector<Eigen::VectorXd>& goals, long max_checks,
    const Termination& termination) {
  // Asked the other way round: RRT-Connect roots its start tree at every
  // start state at once, but takes a further goal state only once its goal
  // tree has grown, which a walled first goal's never does. The search is
  // symmetric; its path is read backwards.
  auto pdef = std::make_shared<ob::ProblemDefinition>(impl_->si);
  ob::ScopedState<> to(impl_->space);
  for (int i = 0; i < impl_->dof; ++i) to[i] = start[i];
  if (!impl_->si->isValid(to.get())) return std::nullopt;
  std::vector<int> root_goal;  // each start state's place in `goals`
  for (std::size_t g = 0; g < goals.size(); ++g) {
    ob::ScopedState<> from(impl_->space);
    for (int i = 0; i < impl_->dof; ++i) from[i] = goals[g][i];
    if (!impl_->si->isValid(from.get())) continue;
    pdef->addStartState(from);
    root_goal.push_back(static_cast<int>(g));
  }
  if (root_goal.empty()) return std::nullopt;
  pdef->setGoalState(to);
  auto reversed = solveExactly(impl_->si, pdef, checks_, max_checks, termination);
  if (!reversed) return std::nullopt;
  Connection out;
  out.path.assign(reversed->rbegin(), reversed->rend());
  for (int g : root_goal)
    if (goals[static_cast<std::size_t>(g)] == out.path.back()) out.goal = g;
  if (out.goal < 0) return std::nullopt;  // never: the path begins at a start state, copied
  return out;
}

}  // namespace reachgraph
