# Benchmark harness (docs/performance.md): fillerpack_bench times one scene through the public
# Simulation API; fillerpack_kernels (Google Benchmark, only if it is installed) times the
# neighbour-list build, the pair loop and a whole step on a 4000-sphere fluid.
add_executable(fillerpack_bench
  scene_bench.cpp
  bench_options.cpp
  bench_measure.cpp
  bench_report.cpp
  peak_memory.cpp)
target_link_libraries(fillerpack_bench PRIVATE fillerpack_core)
# Cost per sphere-step of several scenes in interleaved rounds, as ratios with error bars (the N scaling).
add_executable(fillerpack_scaling scaling.cpp bench_options.cpp)
target_link_libraries(fillerpack_scaling PRIVATE fillerpack_core)
# How close a scene comes to the guard thresholds (docs/hard-cases.md).
add_executable(fillerpack_guard_margins guard_margins.cpp)
target_link_libraries(fillerpack_guard_margins PRIVATE fillerpack_core)

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(fillerpack_kernels kernels.cpp)
  target_link_libraries(fillerpack_kernels PRIVATE fillerpack_core benchmark::benchmark)
  target_compile_definitions(fillerpack_kernels PRIVATE FPK_BENCH_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenes")
else()
  message(STATUS "Google Benchmark not found: fillerpack_kernels is not built (Debian: apt-get install libbenchmark-dev)")
endif()

# One fast test keeps the tool from rotting: 50 steps of 216 spheres must report a speed.
# (The root enables testing after tools/ is added, so this directory enables it for itself.)
if(FPK_BUILD_TESTS)
  enable_testing()
  add_test(NAME bench_smoke
           COMMAND fillerpack_bench ${CMAKE_CURRENT_SOURCE_DIR}/scenes/smoke.scene --warmup 10 --steps 50 --threads 2)
  set_tests_properties(bench_smoke PROPERTIES TIMEOUT 60
                       PASS_REGULAR_EXPRESSION "speed +[0-9.]+ steps/s, [0-9.e+]+ sphere-steps/s")
  add_test(NAME guard_margins_smoke
           COMMAND fillerpack_guard_margins ${PROJECT_SOURCE_DIR}/tests/hard/box_barely.scene 1100)
  set_tests_properties(guard_margins_smoke PROPERTIES TIMEOUT 120
                       PASS_REGULAR_EXPRESSION "after step 1000: omega dt [0-9.e+-]+\\.\\.[0-9.e+-]+ \\(max at step [0-9]+\\); T_trans/T_eq [0-9.]+")
  add_test(NAME scaling_smoke
           COMMAND fillerpack_scaling --rounds 2 --round-seconds 1 --min-steps 5 --warmup 10
                   ${CMAKE_CURRENT_SOURCE_DIR}/scenes/smoke.scene ${CMAKE_CURRENT_SOURCE_DIR}/scenes/smoke.scene)
  set_tests_properties(scaling_smoke PROPERTIES TIMEOUT 60
                       PASS_REGULAR_EXPRESSION "smoke +216 +[0-9]+ +any +[0-9.]+ +[0-9.]+ +[0-9.]+ +[-0-9.]+ +1\\.000, 1\\.000 \\+- 0\\.000")
  add_test(NAME scaling_cpu_not_allowed
           COMMAND fillerpack_scaling --threads 1 --cpu 1023 ${CMAKE_CURRENT_SOURCE_DIR}/scenes/smoke.scene
                   ${CMAKE_CURRENT_SOURCE_DIR}/scenes/smoke.scene)
  set_tests_properties(scaling_cpu_not_allowed PROPERTIES TIMEOUT 60
                       PASS_REGULAR_EXPRESSION "option --cpu: this process may not run on CPU 1023")
  # Two threads against one thread pinned to each of two CPUs: the parallel efficiency line.
  add_test(NAME scaling_thread_efficiency_smoke
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/efficiency_smoke.sh $<TARGET_FILE:fillerpack_scaling>
                   ${CMAKE_CURRENT_SOURCE_DIR}/scenes/smoke.scene)
  set_tests_properties(scaling_thread_efficiency_smoke PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77
                       PASS_REGULAR_EXPRESSION "smoke +216 +1 +[0-9]+ .*parallel efficiency \\(speed / sum of the one-thread speeds\\): [0-9.]+, ")
  add_test(NAME scaling_needs_two_scenes COMMAND fillerpack_scaling ${CMAKE_CURRENT_SOURCE_DIR}/scenes/smoke.scene)
  set_tests_properties(scaling_needs_two_scenes PROPERTIES TIMEOUT 60 PASS_REGULAR_EXPRESSION "give at least two scenes")
  add_test(NAME bench_bad_option_is_reported COMMAND fillerpack_bench ${CMAKE_CURRENT_SOURCE_DIR}/scenes/smoke.scene --steps 0)
  set_tests_properties(bench_bad_option_is_reported PROPERTIES TIMEOUT 60
                       PASS_REGULAR_EXPRESSION "option --steps: '0' is not a whole number in 1\\.\\.")
endif()
