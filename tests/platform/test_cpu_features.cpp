// The x86-64 levels read from cpuid (lib/platform/cpu_features.h) agree with what Linux reports for this CPU
// and, under GCC, with __builtin_cpu_supports; and FPK_KERNEL_ISA=auto runs the widest kernel they allow,
// under every compiler.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "force/pair_kernel.h"
#include "platform/cpu_features.h"

namespace fpk {
namespace {

#if defined(__x86_64__) && defined(__linux__)
std::set<std::string> linux_cpu_flags() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("flags", 0) != 0) continue;
    std::istringstream words(line.substr(line.find(':') + 1));
    std::set<std::string> flags;
    for (std::string w; words >> w;) flags.insert(w);
    return flags;
  }
  return {};
}

bool has_all(const std::set<std::string>& flags, std::initializer_list<const char*> names) {
  for (const char* n : names)
    if (!flags.count(n)) return false;
  return true;
}

TEST(CpuFeatures, LevelsAgreeWithLinuxCpuFlags) {
  const std::set<std::string> f = linux_cpu_flags();
  if (f.empty()) GTEST_SKIP() << "/proc/cpuinfo has no flags line";
  // Linux clears avx and the AVX-512 flags where the OS does not save their registers. (LZCNT, which Linux
  // shows as abm on some CPUs only, is left out of the comparison.)
  const bool v3 = has_all(f, {"pni", "ssse3", "sse4_1", "sse4_2", "popcnt", "cx16", "lahf_lm", "xsave", "avx",
                              "avx2", "bmi1", "bmi2", "f16c", "fma", "movbe"});
  const bool v4 = v3 && has_all(f, {"avx512f", "avx512bw", "avx512cd", "avx512dq", "avx512vl"});
  EXPECT_EQ(x86_levels_of_this_cpu().v3, v3);
  EXPECT_EQ(x86_levels_of_this_cpu().v4, v4);
}

#if defined(__GNUC__) && !defined(__clang__)
TEST(CpuFeatures, LevelsAgreeWithGcc) {
  EXPECT_EQ(x86_levels_of_this_cpu().v3, __builtin_cpu_supports("x86-64-v3") != 0);
  EXPECT_EQ(x86_levels_of_this_cpu().v4, __builtin_cpu_supports("x86-64-v4") != 0);
}
#endif
#endif

TEST(CpuFeatures, AutoPicksTheWidestKernelTheCpuRuns) {
  const X86Levels cpu = x86_levels_of_this_cpu();
  const char* cap_env = std::getenv("FPK_KERNEL_LEVEL");
  const std::string cap = cap_env ? cap_env : "";
  std::string expected = "baseline";  // FPK_KERNEL_ISA=generic, or not x86-64
#if defined(FPK_TEST_X86_KERNEL_V3)
  if (cpu.v3 && cap != "baseline") expected = "x86-64-v3 (AVX2)";
#endif
#if defined(FPK_TEST_X86_KERNEL_V4)
  if (cpu.v4 && cap != "baseline" && cap != "x86-64-v3") expected = "x86-64-v4 (AVX-512)";
#endif
  EXPECT_EQ(pair_kernel_isa(), expected) << "FPK_KERNEL_LEVEL=" << cap;
#if !defined(__x86_64__)
  EXPECT_FALSE(cpu.v3 || cpu.v4);
#endif
}

}  // namespace
}  // namespace fpk
