// fillerpack command-line tool: dispatches to the subcommands and turns errors
// into one-line messages and exit statuses (exit_codes.h).
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "commands.h"
#include "exit_codes.h"
#include "math/error.h"
#include "options.h"
#include "parallel/memory_policy.h"
#include "usage.h"

namespace {

int help(const std::vector<std::string>& args) {
  if (args.empty()) {
    std::printf("%s", cli::kMainUsage);
    return cli::kExitOk;
  }
  const char* text = cli::usage_of(args[0]);
  if (!text) {
    std::fprintf(stderr, "fillerpack help: unknown command '%s' (commands: run, check, validate, analyze, sweep)\n", args[0].c_str());
    return cli::kExitUsage;
  }
  std::printf("%s", text);
  return cli::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  fpk::keep_large_blocks_mapped();  // parallel/memory_policy.h: the peak at 10^6 spheres
  const std::vector<std::string> all(argv + 1, argv + argc);
  if (all.empty()) {
    std::fprintf(stderr, "%s", cli::kMainUsage);
    return cli::kExitUsage;
  }
  const std::string& command = all[0];
  const std::vector<std::string> args(all.begin() + 1, all.end());
  try {
    if (command == "--help" || command == "-h" || command == "help") return help(args);
    if (command == "--version") {
      std::printf("fillerpack %s\n", FPK_VERSION_STRING);
      return cli::kExitOk;
    }
    if (command == "run") return cli::cmd_run(args);
    if (command == "check") return cli::cmd_check(args);
    if (command == "validate") return cli::cmd_validate(args);
    if (command == "analyze") return cli::cmd_analyze(args);
    if (command == "sweep") return cli::cmd_sweep(args);
    std::fprintf(stderr, "fillerpack: unknown command '%s' (commands: run, check, validate, analyze, sweep; see 'fillerpack --help')\n",
                 command.c_str());
    return cli::kExitUsage;
  } catch (const cli::UsageError& e) {
    std::fprintf(stderr, "fillerpack %s: %s (see 'fillerpack help %s')\n", command.c_str(), e.what(), command.c_str());
    return cli::kExitUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fillerpack: error: %s\n", e.what());
    return cli::kExitError;
  }
}
