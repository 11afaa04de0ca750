# Smoke test of tools/plot/snapshot.py and plot_sweep.py. Debian's matplotlib lives with the system
# python, so that one is preferred; without matplotlib the test is skipped with the reason printed.
find_program(FPK_PLOT_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT FPK_PLOT_PYTHON)
  find_package(Python3 COMPONENTS Interpreter QUIET)
  set(FPK_PLOT_PYTHON ${Python3_EXECUTABLE})
endif()
if(FPK_PLOT_PYTHON)
  add_test(NAME plot_smoke COMMAND ${FPK_PLOT_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/plot_smoke_test.py
           $<TARGET_FILE:fillerpack_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/plot_work)
  set_tests_properties(plot_smoke PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77)
else()
  message(STATUS "no python3: the plot smoke test is skipped")
endif()
