#include <cstdlib>
#include <exception>
#include <iostream>

#include "cli/commands.h"
#include "planning/planning_caches.h"

#include <CLI/CLI.hpp>

// CLI11 throws while options are declared only when one is declared wrong:
// a bug of this file, not an input; what a run can throw is caught below.
int main(int argc, char** argv) {  // NOLINT(bugprone-exception-escape)
  using namespace reachgraph::cli;
  CLI::App app{"reachgraph: obstacle-aware task and motion planning for dual-arm cells"};
  app.require_subcommand(1);

  CLI::App* cells =
      app.add_subcommand("cells", "print the built-in cells, or one of them, as JSON");
  std::string cell_name;
  bool with_urdf = false;
  cells->add_option("NAME", cell_name, "one built-in cell, e.g. dual_ur5");
  cells->add_flag("--urdf", with_urdf, "include each robot's URDF text (with NAME)");
  CLI::App* check = app.add_subcommand("check", "reachability of each target by each arm, as JSON");
  std::string check_file;
  check->add_option("FILE", check_file, "plan request (JSON), or - for standard input")->required();

  CLI::App* plan =
      app.add_subcommand("plan", "the task graph and task sequence for a plan request");
  std::string plan_file;
  PlanCommandOptions plan_options;
  plan->add_option("FILE", plan_file, "plan request (JSON), or - for standard input")->required();
  plan->add_option("--planner", plan_options.planner, "min_removal (default) or rrt_connect")
      ->check(CLI::IsMember({"min_removal", "rrt_connect"}));
  plan->add_option("--seed", plan_options.seed, "overrides options.seed")
      ->check(CLI::NonNegativeNumber);
  plan->add_option("--format", plan_options.format,
                   "json (default), dot (the graph) or csv (the sequence)")
      ->check(CLI::IsMember({"json", "dot", "csv"}));
  plan->add_option("--urscript", plan_options.urscript,
                   "print ROBOT's URScript program instead (e.g. R1)");
  plan->add_option("--sync", plan_options.sync,
                   "with --urscript: io (default; the step handshake of docs/urscript-sync.md) "
                   "or none (open-loop: start both programs together)")
      ->check(CLI::IsMember({"io", "none"}));
  plan->add_option("--sync-output", plan_options.sync_output,
                   "with --sync io: the handshake's first standard digital output (default 0)")
      ->check(CLI::Range(0, 6));
  plan->add_option("--sync-input", plan_options.sync_input,
                   "with --sync io: the handshake's first standard digital input (default 0)")
      ->check(CLI::Range(0, 6));
  plan->add_flag("--stages", plan_options.stages,
                 "also print the seconds of each stage of the plan on standard error");

  CLI::App* verify = app.add_subcommand(
      "verify", "replay a result over its request's scene and report what would go wrong");
  std::string verify_request, verify_result;
  verify->add_option("REQUEST", verify_request, "the plan request (JSON)")->required();
  verify
      ->add_option("RESULT", verify_result,
                   "a result document for it (JSON), or - for standard input")
      ->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error) == 0 ? kExitOk : kExitBadRequest;
  }
  // Roadmaps kept between runs, so that a plan does not build them each
  // time: REACHGRAPH_ROADMAP_DIR, else the user's cache; "off" for none. One
  // run plans once: the process's caches are this run's.
  const char* roadmaps = std::getenv("REACHGRAPH_ROADMAP_DIR");
  const char* cache_home = std::getenv("XDG_CACHE_HOME");
  const char* home = std::getenv("HOME");
  if (roadmaps) {
    if (std::string(roadmaps) != "off")
      reachgraph::PlanningCaches::process().roadmaps.setDirectory(roadmaps);
  } else if (cache_home && *cache_home) {
    reachgraph::PlanningCaches::process().roadmaps.setDirectory(std::string(cache_home) +
                                                                "/reachgraph/roadmaps");
  } else if (home && *home) {
    reachgraph::PlanningCaches::process().roadmaps.setDirectory(std::string(home) +
                                                                "/.cache/reachgraph/roadmaps");
  }
  try {
    if (app.got_subcommand("cells")) return runCells(cell_name, with_urdf, std::cout, std::cerr);
    if (app.got_subcommand("check")) return runCheck(check_file, std::cout, std::cerr);
    if (app.got_subcommand("verify"))
      return runVerify(verify_request, verify_result, std::cout, std::cerr);
    if (app.got_subcommand("plan")) return runPlan(plan_file, plan_options, std::cout, std::cerr);
  } catch (const std::exception& error) {
    std::cerr << "reachgraph: " << error.what() << "\n";
    return kExitInternal;
  }
  return kExitInternal;
}
