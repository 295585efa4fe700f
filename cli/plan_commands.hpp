// The plan subcommands of rpl. Each takes the arguments after its name and returns the exit
// status: 0 success, 1 failure (a failed plan, a failing golden test, a bad file), 2 usage.
//   rpl run PLAN.rpl --world W [--seed N] [--plan NAME] [--trace FILE] [--dot FILE]
//           [--locations arplace|fixed]
//   rpl trace FILE 'QUERY'
//   rpl flaws FILE [--plan FILE] [--class CLASS]
//   rpl plan PLAN.rpl --world W [--seeds N] [--timeout S] [--max-iterations K] [--out NEW.rpl]
//            [--report FILE.json] [--plan NAME] [--locations arplace|fixed]
//   rpl test DIR [--update]
//   rpl arplace --cup X,Y[,SXX,SXY,SYY] ... (the online ARPLACE, no simulator)
#pragma once

#include <string>
#include <vector>

namespace arplan::cli {

int run_command(const std::vector<std::string>& args);
int trace_command(const std::vector<std::string>& args);
int flaws_command(const std::vector<std::string>& args);
int plan_command(const std::vector<std::string>& args);
int golden_test_command(const std::vector<std::string>& args);
int arplace_command(const std::vector<std::string>& args);

}  // namespace arplan::cli
