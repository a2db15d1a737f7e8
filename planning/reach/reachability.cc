#include "planning/reach/reachability.h"

#include <stdexcept>

#include "planning/collision/collision_world.h"
#include "planning/kinematics/inverse_kinematics.h"
#include "planning/scene/grasps.h"

namespace reachgraph {

ReachabilityReport checkReachability(const PlanRequest& request) {
  if (!request.cell) throw std::invalid_argument("plan request without a cell");
  const Cell& cell = *request.cell;
  const CollisionWorld world(cell, request.objects);
  std::vector<std::unique_ptr<InverseKinematics>> solvers;
  for (const RobotModel& robot : cell.robots) solvers.push_back(makeInverseKinematics(robot.chain));

  AutoGraspOptions grasp_options;
  grasp_options.count = request.options.grasps_per_object;

  ReachabilityReport report;
  for (const Target& target : request.targets) {
    const int object_index = request.objectIndex(target.object);
    if (object_index < 0)
      throw std::invalid_argument("target names unknown object " + target.object);
    const SceneObject& object = request.objects[object_index];
    const std::vector<Grasp> grasps = graspsOf(object, grasp_options);
    for (std::size_t r = 0; r < cell.robots.size(); ++r) {
      const RobotModel& robot = cell.robots[r];
      TargetArmReport entry;
      entry.object = object.id;
      entry.robot = robot.name;
      entry.assigned = !target.robot || *target.robot == robot.name;
      entry.ik_solver = solvers[r]->name();
      entry.grasps = static_cast<int>(grasps.size());
      const Pose X_BW = robot.X_WB.inverse();
      for (std::size_t g = 0; g < grasps.size(); ++g) {
        GraspReport grasp_report;
        grasp_report.index = static_cast<int>(g);
        grasp_report.X_WG = object.X_WO * grasps[g].X_OG;
        bool free_of_fixed = false;
        bool free = false;
        for (const Eigen::VectorXd& q : solvers[r]->solve(X_BW * grasp_report.X_WG)) {
          RobotCheckOptions options;
          options.grasp_object = object_index;
          options.collect_fixed = true;
          const RobotContacts contacts = world.checkRobot(static_cast<int>(r), q, options);
          IkSolutionReport solution;
          solution.q = q;
          solution.fixed_collision = contacts.fixed;
          solution.self_collision = contacts.self;
          for (int hit : contacts.fixed_hits) solution.fixed_objects.push_back(world.fixedId(hit));
          for (int index : contacts.removable.elements())
            solution.removable.push_back(request.objects[index].id);
          solution.touches_target = contacts.grasp_object_by_arm;
          const bool usable = contacts.valid() && !contacts.grasp_object_by_arm;
          free_of_fixed = free_of_fixed || usable;
          free = free || (usable && contacts.removable.empty());
          grasp_report.solutions.push_back(std::move(solution));
        }
        if (!grasp_report.solutions.empty()) ++entry.reachable;
        if (free_of_fixed) ++entry.free_of_fixed;
        if (free) ++entry.free;
        entry.grasp_reports.push_back(std::move(grasp_report));
      }
      report.entries.push_back(std::move(entry));
    }
  }
  return report;
}

}  // namespace reachgraph
