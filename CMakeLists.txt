cmake_minimum_required(VERSION 3.20)
project(fillerpack VERSION 0.2.0 LANGUAGES C CXX)

# The C header carries the version and ABI macros; they must agree with the project version.
file(STRINGS ${PROJECT_SOURCE_DIR}/capi/fillerpack.h FPK_HEADER_MACROS REGEX "^#define FPK_(VERSION_[A-Z]+|ABI_VERSION) ")
foreach(line ${FPK_HEADER_MACROS})
  string(REGEX REPLACE "^#define (FPK_[A-Z_]+) ([0-9]+).*" "\\1;\\2" pair "${line}")
  list(GET pair 0 name)
  list(GET pair 1 value)
  set(${name}_FROM_HEADER ${value})
endforeach()
set(FPK_ABI_VERSION ${FPK_ABI_VERSION_FROM_HEADER})
if(NOT "${FPK_VERSION_MAJOR_FROM_HEADER}.${FPK_VERSION_MINOR_FROM_HEADER}.${FPK_VERSION_PATCH_FROM_HEADER}" STREQUAL PROJECT_VERSION)
  message(FATAL_ERROR "capi/fillerpack.h says version ${FPK_VERSION_MAJOR_FROM_HEADER}.${FPK_VERSION_MINOR_FROM_HEADER}.${FPK_VERSION_PATCH_FROM_HEADER}, CMakeLists.txt says ${PROJECT_VERSION}")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FPK_BUILD_TESTS "Build the unit, determinism and golden tests" ON)
option(FPK_WERROR "Treat warnings as errors (CI)" OFF)
option(FPK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# Determinism contract (SPEC section 5): no FMA contraction, no fast-math, anywhere.
# -fno-math-errno only drops the errno side effect of sqrt (no program here reads errno after maths): the
# compiler may then inline sqrt and vectorise it; the result stays the correctly rounded IEEE square root.
add_compile_options(-ffp-contract=off -fno-fast-math -fno-math-errno -Wall -Wextra)
if(FPK_WERROR)
  add_compile_options(-Werror)
endif()
if(FPK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)

file(GLOB_RECURSE FPK_CORE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/lib/*.cpp)
add_library(fillerpack_core STATIC ${FPK_CORE_SOURCES})
target_include_directories(fillerpack_core PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(fillerpack_core PUBLIC Threads::Threads)
target_compile_definitions(fillerpack_core PUBLIC FPK_VERSION_STRING="${PROJECT_VERSION}")

# The integrator's sphere passes vectorise only when GCC may if-convert their range tests (an ordered comparison
# may raise an FP exception flag, so under -ftrapping-math it keeps them as branches). -fno-trapping-math changes
# no value, only whether exception flags may be raised speculatively, and nothing here reads or traps on them.
# The same holds for the list build's distance loops (only run_distances vectorised without it, and only on
# AVX2 and AVX-512).
set_source_files_properties(${PROJECT_SOURCE_DIR}/lib/integrate/point_kernels.cpp
  ${PROJECT_SOURCE_DIR}/lib/neighbor/distance_kernels.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math")

# The pair kernel is also compiled for x86-64-v3 (AVX2) and x86-64-v4 (AVX-512) and picked at run time
# (lib/force/pair_kernel.h): the same bits, wider vectors. FPK_KERNEL_ISA=generic turns this off.
set(FPK_KERNEL_ISA "auto" CACHE STRING "Pair kernels: auto (x86-64 multi-versioned) or generic")
include(CheckCXXCompilerFlag)
if(FPK_KERNEL_ISA STREQUAL "auto" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  foreach(level 3 4)
    check_cxx_compiler_flag(-march=x86-64-v${level} FPK_HAVE_MARCH_X86_64_V${level})
    if(FPK_HAVE_MARCH_X86_64_V${level})
      # AVX2 has no masked operations: GCC if-converts the force loop's range tests (vectorises it) only under
      # -fno-trapping-math, which changes no value (see point_kernels.cpp above). AVX-512 masks them anyway.
      set(kernel_options "-march=x86-64-v${level};-mtune=generic")
      if(level EQUAL 3)
        list(APPEND kernel_options "-fno-trapping-math")
      endif()
      set_source_files_properties(${PROJECT_SOURCE_DIR}/lib/force/pair_kernel_x86_v${level}.cpp PROPERTIES
        COMPILE_OPTIONS "${kernel_options}" COMPILE_DEFINITIONS FPK_KERNEL_X86_V${level})
      set_property(SOURCE ${PROJECT_SOURCE_DIR}/lib/force/pair_kernel.cpp APPEND PROPERTY
        COMPILE_DEFINITIONS FPK_KERNEL_X86_V${level})
      # the list build's candidate scan (lib/neighbor/distance_kernels.h)
      set_source_files_properties(${PROJECT_SOURCE_DIR}/lib/neighbor/scan_run_x86_v${level}.cpp PROPERTIES
        COMPILE_OPTIONS "-march=x86-64-v${level};-mtune=generic" COMPILE_DEFINITIONS FPK_KERNEL_X86_V${level})
      set_property(SOURCE ${PROJECT_SOURCE_DIR}/lib/neighbor/distance_kernels.cpp APPEND PROPERTY
        COMPILE_DEFINITIONS FPK_KERNEL_X86_V${level})
      list(APPEND FPK_X86_KERNEL_LEVELS ${level})  # tests/platform: the widest the CPU runs is picked
    endif()
  endforeach()
endif()

add_subdirectory(capi)
add_subdirectory(tools)
include(cmake/install.cmake)

if(FPK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
