# FPK_TEST_SET=all builds every test. FPK_TEST_SET=platform builds only what proves that a CPU gives the same
# bits (the golden hashes, the determinism tests, the pinned set-up bits, the checkpoint that crosses
# platforms): the set a cross build runs under an emulator (README, "Other compilers and CPUs").
set(FPK_TEST_SET "all" CACHE STRING "Tests to build: all, or platform (golden, determinism, portability)")
set_property(CACHE FPK_TEST_SET PROPERTY STRINGS all platform)
if(NOT FPK_TEST_SET MATCHES "^(all|platform)$")
  message(FATAL_ERROR "FPK_TEST_SET=${FPK_TEST_SET}: expected all or platform")
endif()

# A cross build finds no GoogleTest for its target: it builds Debian's sources (libgtest-dev) instead.
find_package(GTest QUIET)
if(NOT GTest_FOUND)
  set(FPK_GTEST_SOURCE_DIR "/usr/src/googletest" CACHE PATH "GoogleTest sources, built where no GTest package is found")
  if(NOT EXISTS ${FPK_GTEST_SOURCE_DIR}/CMakeLists.txt)
    message(FATAL_ERROR "GoogleTest not found, and no sources at FPK_GTEST_SOURCE_DIR=${FPK_GTEST_SOURCE_DIR} "
                        "(Debian: apt-get install libgtest-dev)")
  endif()
  set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  add_subdirectory(${FPK_GTEST_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
endif()
include(GoogleTest)

if(FPK_TEST_SET STREQUAL "platform")
  file(GLOB FPK_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/golden/*.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/determinism/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/portability/*.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/platform/*.cpp)
else()
  file(GLOB FPK_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
  # Fuzz targets and fault drivers are programs of their own (tests/fuzz/tests.cmake, tests/fault/tests.cmake).
  list(FILTER FPK_TEST_SOURCES EXCLUDE REGEX "/tests/(fuzz|fault)/")
endif()
add_executable(fpk_tests ${FPK_TEST_SOURCES})
target_link_libraries(fpk_tests PRIVATE fillerpack_core GTest::gtest_main)
target_include_directories(fpk_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(fpk_tests PRIVATE FPK_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
                           FPK_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
# An emulator runs a test up to several times slower (and a loaded machine slower still): wider limits there.
if(CMAKE_CROSSCOMPILING_EMULATOR)
  gtest_discover_tests(fpk_tests DISCOVERY_TIMEOUT 300 PROPERTIES TIMEOUT 1800)
else()
  gtest_discover_tests(fpk_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endif()
foreach(level ${FPK_X86_KERNEL_LEVELS})
  target_compile_definitions(fpk_tests PRIVATE FPK_TEST_X86_KERNEL_V${level})
endforeach()
# The golden hashes again with the narrower kernels forced (lib/platform/cpu_features.h): every kernel this
# build has gives the pinned bits on this CPU. A level the CPU lacks runs the next lower one.
if(FPK_X86_KERNEL_LEVELS)
  foreach(level baseline x86-64-v3)
    add_test(NAME golden_with_kernel_${level}
             COMMAND fpk_tests --gtest_filter=Golden.*:GoldenSetup.*:PortableCheckpoint.*:CpuFeatures.AutoPicks*)
    set_tests_properties(golden_with_kernel_${level} PROPERTIES ENVIRONMENT FPK_KERNEL_LEVEL=${level} TIMEOUT 900)
  endforeach()
  # No code compiled for a wider level can stand in for the baseline's (lib/platform/isa_variant.h).
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND AND CMAKE_NM)
    add_test(NAME isa_variants_share_no_symbols
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/platform/isa_variant_symbols.py ${CMAKE_NM}
                     pair_forces.cpp.o "$<JOIN:$<TARGET_OBJECTS:fillerpack_core>,|>")
  endif()
endif()

add_executable(fpk_golden golden_tool.cpp)
target_link_libraries(fpk_golden PRIVATE fillerpack_core)
target_include_directories(fpk_golden PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(fpk_golden PRIVATE FPK_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

include(${CMAKE_CURRENT_SOURCE_DIR}/portability/tests.cmake)
if(FPK_TEST_SET STREQUAL "platform")
  return()
endif()

# Each area owns its own test list.
include(${CMAKE_CURRENT_SOURCE_DIR}/lint/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/cli/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/capi/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/install/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/fortran/tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/python/tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/theory/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/hard/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/fault/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/plot/tests.cmake)
