# Fortran host test of the C ABI through the fillerpack Fortran module (tools/fortran/fillerpack.f90).
# Included (OPTIONAL) from tests/CMakeLists.txt at directory scope. Without a Fortran compiler the test is
# skipped with a warning, unless FPK_REQUIRE_FORTRAN is ON (CI), which makes that an error.
option(FPK_REQUIRE_FORTRAN "Fail the configure when no Fortran compiler is found (CI)" OFF)

include(CheckLanguage)
check_language(Fortran)
if(NOT CMAKE_Fortran_COMPILER)
  if(FPK_REQUIRE_FORTRAN)
    message(FATAL_ERROR "FPK_REQUIRE_FORTRAN is ON but no Fortran compiler was found (Debian: apt-get install gfortran)")
  endif()
  message(WARNING "No Fortran compiler found: the Fortran bindings test host_fortran is skipped "
                  "(Debian: apt-get install gfortran)")
  return()
endif()
enable_language(Fortran)

# The bindings module, compiled once; its .mod goes to a folder of its own.
set(FPK_FORTRAN_MODULE_DIR ${CMAKE_CURRENT_BINARY_DIR}/fortran_modules)
add_library(fpk_fortran_bindings STATIC ${PROJECT_SOURCE_DIR}/tools/fortran/fillerpack.f90)
set_target_properties(fpk_fortran_bindings PROPERTIES Fortran_MODULE_DIRECTORY ${FPK_FORTRAN_MODULE_DIR})
target_include_directories(fpk_fortran_bindings PUBLIC ${FPK_FORTRAN_MODULE_DIR})
target_link_libraries(fpk_fortran_bindings PUBLIC fillerpack)

add_library(fpk_fortran_test_checks STATIC ${CMAKE_CURRENT_LIST_DIR}/test_checks.f90)
set_target_properties(fpk_fortran_test_checks PROPERTIES
                      Fortran_MODULE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fortran_modules/test_checks)
target_include_directories(fpk_fortran_test_checks PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/fortran_modules/test_checks)
target_link_libraries(fpk_fortran_test_checks PUBLIC fpk_fortran_bindings)

add_executable(fpk_fortran_host ${CMAKE_CURRENT_LIST_DIR}/host_test.f90)
set_target_properties(fpk_fortran_host PROPERTIES
                      Fortran_MODULE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fortran_modules/host_test
                      LINKER_LANGUAGE Fortran)
target_link_libraries(fpk_fortran_host PRIVATE fpk_fortran_test_checks)

add_executable(fpk_fortran_blend ${CMAKE_CURRENT_LIST_DIR}/blend_test.f90)
set_target_properties(fpk_fortran_blend PROPERTIES
                      Fortran_MODULE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fortran_modules/blend_test
                      LINKER_LANGUAGE Fortran)
target_link_libraries(fpk_fortran_blend PRIVATE fpk_fortran_test_checks)

# Standard Fortran 2008 only (gfortran); the project's -Wall -Wextra (-Werror) apply as to every language.
if(CMAKE_Fortran_COMPILER_ID STREQUAL "GNU")
  foreach(t fpk_fortran_bindings fpk_fortran_test_checks fpk_fortran_host fpk_fortran_blend)
    target_compile_options(${t} PRIVATE $<$<COMPILE_LANGUAGE:Fortran>:-std=f2008 -pedantic>)
  endforeach()
endif()

add_test(NAME host_fortran
         COMMAND fpk_fortran_host ${PROJECT_SOURCE_DIR}/tests/golden/hosts_100steps.hash
                 ${PROJECT_SOURCE_DIR}/tests/data/hosts.scene)
set_tests_properties(host_fortran PROPERTIES TIMEOUT 300)
add_test(NAME host_fortran_blend
         COMMAND fpk_fortran_blend ${PROJECT_SOURCE_DIR}/tests/data/blend.scene)
set_tests_properties(host_fortran_blend PROPERTIES TIMEOUT 300)
