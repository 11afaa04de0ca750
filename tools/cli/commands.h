// The subcommands. Each takes its arguments (after the subcommand's name) and
// returns the process exit status; errors are thrown (UsageError, fpk::Error).
#pragma once

#include <string>
#include <vector>

namespace cli {

int cmd_run(const std::vector<std::string>& args);
int cmd_check(const std::vector<std::string>& args);
int cmd_validate(const std::vector<std::string>& args);
int cmd_analyze(const std::vector<std::string>& args);
int cmd_sweep(const std::vector<std::string>& args);

}  // namespace cli
