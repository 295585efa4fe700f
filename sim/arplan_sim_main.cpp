// The standalone `arplan-sim` program: the `rpl sim` subcommands, usable before the `rpl`
// front end in cli/ dispatches to them.
#include <iostream>
#include <string>
#include <vector>

#include "sim/sim_command.hpp"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  return arplan::sim::run_sim_command(args, std::cout, std::cerr);
}
