# The planning library: geometry, robots, kinematics, collision, planners.
# No JSON and no HTTP here; third parties stay PRIVATE where our headers allow.
# SHA-256 for the keys of caches that all clients share.
find_package(OpenSSL REQUIRED)
add_library(reachgraph_planning
  detail/sha256.cc
  detail/helper_thread.cc
  geometry/shape.cc
  stage_times.cc
  geometry/mesh_loader.cc
  geometry/detail/assimp_import.cc
  geometry/detail/mesh_import_gate.cc
  scene/grasps.cc
  kinematics/kinematic_chain.cc
  kinematics/newton_steps.cc
  kinematics/inverse_kinematics.cc
  kinematics/ur_inverse_kinematics.cc
  kinematics/numeric_inverse_kinematics.cc
  kinematics/kinematics_memory.cc
  kinematics/arm_kinematics.cc
  robot/robot_model.cc
  robot/robot_digest.cc
  robot/builtin_cells.cc
  collision/collision_world.cc
  collision/segment_clear_of.cc
  collision/detail/narrow_phase.cc
  collision/detail/separating_axes.cc
  collision/detail/posed_bodies.cc
  collision/self_collision_filter.cc
  collision/detail/fcl_geometry.cc
  collision/detail/inscribed_capsule.cc
  reach/reachability.cc
  motion/path_checks.cc
  motion/path_shortcut.cc
  motion/grasp_goals.cc
  motion/roadmap.cc
  motion/roadmap_cache.cc
  motion/object_contacts.cc
  motion/rrt_connect_bridge.cc
  motion/rrt_connect_planner.cc
  motion/min_removal_planner.cc
  motion/min_removal_growth.cc
  motion/motion_planner.cc
  motion/memoized_planner.cc
  motion/free_motion.cc
  motion/free_motion_memo.cc
  motion/detail/search_graph.cc
  task/task_graph.cc
  task/task_planner.cc
  task/detail/backtracking.cc
  task/detail/graph_expansion.cc
  task/task_distribution.cc
  execution/trajectory.cc
  execution/time_parameterization.cc
  execution/arm_coordination.cc
  execution/swept_bounds.cc
  execution/executable_plan_builder.cc
  verify/plan_checker.cc
  verify/plan_collision_replay.cc
  plan_solver.cc
  planning_caches.cc
)
target_include_directories(reachgraph_planning PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachgraph_planning
  PUBLIC Eigen3::Eigen
  PRIVATE reachgraph_warnings fcl urdfdom::urdfdom_model tinyxml assimp::assimp reachgraph_ompl OpenSSL::Crypto)
