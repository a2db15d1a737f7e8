#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "cli/commands.h"

int main(int argc, char** argv) {
  using namespace reachgraph::cli;
  CLI::App app{"reachgraph: obstacle-aware task and motion planning for dual-arm cells"};
  app.require_subcommand(1);

  CLI::App* cells = app.add_subcommand("cells", "print the built-in cells, or one of them, as JSON");
  std::string cell_name;
  bool with_urdf = false;
  cells->add_option("NAME", cell_name, "one built-in cell, e.g. dual_ur5");
  cells->add_flag("--urdf", with_urdf, "include each robot's URDF text (with NAME)");
  CLI::App* check = app.add_subcommand("check", "reachability of each target by each arm, as JSON");
  std::string check_file;
  check->add_option("FILE", check_file, "plan request (JSON), or - for standard input")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error) == 0 ? kExitOk : kExitBadRequest;
  }
  try {
    if (app.got_subcommand("cells")) return runCells(cell_name, with_urdf, std::cout, std::cerr);
    if (app.got_subcommand("check")) return runCheck(check_file, std::cout, std::cerr);
  } catch (const std::exception& error) {
    std::cerr << "reachgraph: " << error.what() << "\n";
    return kExitInternal;
  }
  return kExitInternal;
}
