add_executable(fillerpack_cli
  cli/main.cpp
  cli/usage.cpp
  cli/options.cpp
  cli/run_plan.cpp
  cli/cmd_run.cpp
  cli/blend_plan.cpp
  cli/cmd_check.cpp
  cli/cmd_validate.cpp
  cli/cmd_analyze.cpp
  cli/analyze_frames.cpp
  cli/progress.cpp
  cli/interrupt.cpp
  cli/samples.cpp
  cli/text_output.cpp
  cli/run_outputs.cpp
  cli/report.cpp
  cli/resume.cpp
  cli/live_order.cpp
  cli/cmd_sweep.cpp
  cli/sweep_param.cpp
  cli/sweep_table.cpp)
set_target_properties(fillerpack_cli PROPERTIES OUTPUT_NAME fillerpack)
target_link_libraries(fillerpack_cli PRIVATE fillerpack_core)

# Benchmark harness (tools/bench, docs/performance.md); needs nothing beyond the core library.
option(FPK_BENCH "Build the benchmark harness fillerpack_bench (and fillerpack_kernels if Google Benchmark is found)" ON)
if(FPK_BENCH)
  # The root enables testing after adding tools/; enabling it here too puts tools/bench's smoke test in CTest.
  if(FPK_BUILD_TESTS)
    enable_testing()
  endif()
  add_subdirectory(bench)
endif()
