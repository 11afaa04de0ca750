// fillerpack command-line tool: dispatches to the subcommands, answers -h / --help for each, and turns
// errors into one-line messages and exit statuses (exit_codes.h).
#include <algorithm>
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

struct Command {
  const char* name;
  int (*run)(const std::vector<std::string>& args);
};

constexpr Command kCommands[] = {{"run", cli::cmd_run},           {"check", cli::cmd_check},
                                 {"validate", cli::cmd_validate}, {"analyze", cli::cmd_analyze},
                                 {"sweep", cli::cmd_sweep}};

std::string command_list() {
  std::string s;
  for (const Command& c : kCommands) s += (s.empty() ? "" : ", ") + std::string(c.name);
  return s;
}

int help(const std::vector<std::string>& args) {
  if (args.empty()) {
    std::printf("%s", cli::kMainUsage);
    return cli::kExitOk;
  }
  const char* text = cli::usage_of(args[0]);
  if (!text) {
    std::fprintf(stderr, "fillerpack help: unknown command '%s' (commands: %s)\n", args[0].c_str(),
                 command_list().c_str());
    return cli::kExitUsage;
  }
  std::printf("%s", text);
  return cli::kExitOk;
}

// -h or --help anywhere among a subcommand's arguments asks for its usage, whatever else is given.
bool asks_for_help(const std::vector<std::string>& args) {
  return std::any_of(args.begin(), args.end(), [](const std::string& a) { return a == "-h" || a == "--help"; });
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
    for (const Command& c : kCommands)
      if (command == c.name) return asks_for_help(args) ? help({command}) : c.run(args);
    std::fprintf(stderr, "fillerpack: unknown command '%s' (commands: %s; see 'fillerpack --help')\n", command.c_str(),
                 command_list().c_str());
    return cli::kExitUsage;
  } catch (const cli::UsageError& e) {
    std::fprintf(stderr, "fillerpack %s: %s (see 'fillerpack help %s')\n", command.c_str(), e.what(), command.c_str());
    return cli::kExitUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fillerpack: error: %s\n", e.what());
    return cli::kExitError;
  }
}
