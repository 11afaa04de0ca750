# Source lints (tools/lint/): the determinism contract's platform maths, the include layers (each with a
# self-test: a lint that cannot fail guards nothing), and that CI runs the README's test command.
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_test(NAME lint_platform_math COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/lint/platform_math.py
           ${PROJECT_SOURCE_DIR})
  add_test(NAME lint_platform_math_self_test COMMAND ${Python3_EXECUTABLE}
           ${PROJECT_SOURCE_DIR}/tools/lint/platform_math.py --self-test)
  add_test(NAME lint_ci_runs_readme COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/lint/ci_runs_readme.py
           ${PROJECT_SOURCE_DIR})
  add_test(NAME lint_include_layers COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/lint/include_layers.py
           ${PROJECT_SOURCE_DIR})
  add_test(NAME lint_include_layers_self_test COMMAND ${Python3_EXECUTABLE}
           ${PROJECT_SOURCE_DIR}/tools/lint/include_layers.py --self-test)
  set_tests_properties(lint_platform_math lint_platform_math_self_test lint_ci_runs_readme lint_include_layers
                       lint_include_layers_self_test PROPERTIES LABELS lint)
else()
  message(STATUS "no python3: the platform-maths lint is not run")
endif()
