# Source lints that guard the determinism contract (tools/lint/). Each has a self-test: a lint that cannot fail
# guards nothing.
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_test(NAME lint_platform_math COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/lint/platform_math.py
           ${PROJECT_SOURCE_DIR})
  add_test(NAME lint_platform_math_self_test COMMAND ${Python3_EXECUTABLE}
           ${PROJECT_SOURCE_DIR}/tools/lint/platform_math.py --self-test)
  set_tests_properties(lint_platform_math lint_platform_math_self_test PROPERTIES LABELS lint)
else()
  message(STATUS "no python3: the platform-maths lint is not run")
endif()
