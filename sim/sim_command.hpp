// The `rpl sim ...` front end as a function, which rpl reaches through the simulator module:
//   scenario --world W --robot X,Y[,THETA] --cup X,Y [--estimate X,Y] [--arm left|right]
//            [--seed N] [--cup-name NAME]                       one episode, JSON on `out`
//   sweep    --world W --cup X,Y --arm left|right --png FILE [--csv FILE] [--seed N]
//            [--threads N] [--extent M] [--cup-name NAME]       success map as PNG and CSV
//   render   --world W --png FILE [--path X,Y[,THETA]]           top-down picture, planned path
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace arplan::sim {

// `args` excludes the program name and the word "sim". Returns 0 on success, 1 when the run
// failed (bad world file, unwritable output), 2 for a usage error.
int run_sim_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace arplan::sim
