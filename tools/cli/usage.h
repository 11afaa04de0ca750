// Usage texts of the fillerpack command and its subcommands.
#pragma once

#include <string>

namespace cli {

extern const char* const kMainUsage;
extern const char* const kRunUsage;
extern const char* const kCheckUsage;
extern const char* const kValidateUsage;
extern const char* const kAnalyzeUsage;
extern const char* const kSweepUsage;

// The usage text of a subcommand, or nullptr if there is no such subcommand.
const char* usage_of(const std::string& command);

}  // namespace cli
