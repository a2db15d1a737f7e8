#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "cli/commands.h"

int main(int argc, char** argv) {
  using namespace reachgraph::cli;
  CLI::App app{"reachgraph: obstacle-aware task and motion planning for dual-arm cells"};
  app.require_subcommand(1);

  app.add_subcommand("cells", "print the built-in cells as JSON");
  CLI::App* check = app.add_subcommand("check", "reachability of each target by each arm, as JSON");
  std::string check_file;
  check->add_option("FILE", check_file, "plan request (JSON), or - for standard input")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error) == 0 ? kExitOk : kExitBadRequest;
  }
  try {
    if (app.got_subcommand("cells")) return runCells(std::cout);
    if (app.got_subcommand("check")) return runCheck(check_file, std::cout, std::cerr);
  } catch (const std::exception& error) {
    std::cerr << "reachgraph: " << error.what() << "\n";
    return kExitInternal;
  }
  return kExitInternal;
}
