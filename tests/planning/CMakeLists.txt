reachgraph_add_tests(reachgraph_planning_tests
  kinematic_chain_test.cc
  inverse_kinematics_test.cc
  robot_model_test.cc
  mesh_loader_test.cc
  grasps_test.cc
  collision_world_test.cc
  self_collision_filter_test.cc
  inscribed_capsule_test.cc
  builtin_cells_test.cc
  reachability_test.cc
  motion_planner_test.cc
  task_planner_test.cc
  task_distribution_test.cc
  time_parameterization_test.cc
  arm_coordination_test.cc
)
target_link_libraries(reachgraph_planning_tests PRIVATE fcl)
