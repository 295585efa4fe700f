// `rpl learn`: a GSM from simulated experience (the paper's Algorithm 1), reached through the
// learning module (learning/learn_module.hpp):
//   learn --world W --arm left|right [--episodes N] [--seed S] [--threads N] --out FILE
//         [--experience FILE.csv | --from-experience FILE.csv]
// It prints the learning statistics beside the paper's on `out`; the progress bar goes to `err`
// when that is std::cerr on a terminal.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace arplan::learning {

// `args` excludes the program name and the word "learn". Returns 0 on success, 1 when learning
// failed (bad world or experience file, unlearnable data, unwritable output), 2 for a usage error.
int run_learn_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace arplan::learning
