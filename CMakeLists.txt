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
set_source_files_properties(${PROJECT_SOURCE_DIR}/lib/integrate/point_loops.cpp
  ${PROJECT_SOURCE_DIR}/lib/neighbor/distance_loops.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math")

# Kernels per instruction set (lib/platform/isa_variant.h, docs/architecture.md "Instruction sets"): on x86-64
# the sources of FPK_PER_ISA_SOURCES are compiled again for x86-64-v3 (AVX2) and x86-64-v4 (AVX-512), each
# through a generated file that includes it, and the sources written for one level (FPK_ONE_ISA_SOURCES_V<n>)
# for theirs; the widest the CPU runs is picked at run time. The same bits, wider vectors.
# FPK_KERNEL_ISA=generic builds the baseline only.
set(FPK_KERNEL_ISA "auto" CACHE STRING "Kernels: auto (x86-64 levels built and picked at run time) or generic")
set(FPK_PER_ISA_SOURCES lib/force/pair_kernel_variant.cpp lib/neighbor/distance_loops.cpp lib/integrate/point_loops.cpp)
# Options a per-ISA source needs at one level only (FPK_X86_V<n>_OPTIONS), next to its own COMPILE_OPTIONS:
# AVX2 has no masked operations, and GCC if-converts the force loop's range tests (vectorises it) only under
# -fno-trapping-math, which changes no value (see point_loops.cpp above). AVX-512 masks them anyway.
set_source_files_properties(${PROJECT_SOURCE_DIR}/lib/force/pair_kernel_variant.cpp PROPERTIES
  FPK_X86_V3_OPTIONS "-fno-trapping-math")
set(FPK_ONE_ISA_SOURCES_V3 lib/neighbor/scan_run_x86_v3.cpp)
set(FPK_ONE_ISA_SOURCES_V4 lib/neighbor/scan_run_x86_v4.cpp)
include(CheckCXXCompilerFlag)
if(FPK_KERNEL_ISA STREQUAL "auto" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  foreach(level 3 4)
    check_cxx_compiler_flag(-march=x86-64-v${level} FPK_HAVE_MARCH_X86_64_V${level})
    if(FPK_HAVE_MARCH_X86_64_V${level})
      set(level_options "-march=x86-64-v${level};-mtune=generic")
      target_compile_definitions(fillerpack_core PRIVATE FPK_BUILT_X86_V${level})
      foreach(src ${FPK_PER_ISA_SOURCES})
        get_filename_component(dir ${src} DIRECTORY)
        get_filename_component(stem ${src} NAME_WE)
        string(REGEX REPLACE "^lib/" "" included ${src})
        set(variant ${PROJECT_BINARY_DIR}/isa/${dir}/${stem}_x86_v${level}.cpp)
        file(CONFIGURE OUTPUT ${variant} CONTENT
          "// Generated by CMake: ${src} compiled for x86-64-v${level} (lib/platform/isa_variant.h).\n#include \"${included}\"\n")
        get_source_file_property(own_options ${PROJECT_SOURCE_DIR}/${src} COMPILE_OPTIONS)
        get_source_file_property(level_only ${PROJECT_SOURCE_DIR}/${src} FPK_X86_V${level}_OPTIONS)
        set(options ${level_options})
        if(own_options)
          list(APPEND options ${own_options})
        endif()
        if(level_only)
          list(APPEND options ${level_only})
        endif()
        target_sources(fillerpack_core PRIVATE ${variant})
        set_source_files_properties(${variant} PROPERTIES COMPILE_OPTIONS "${options}"
          COMPILE_DEFINITIONS FPK_ISA_X86_V${level})
      endforeach()
      foreach(src ${FPK_ONE_ISA_SOURCES_V${level}})
        set_source_files_properties(${PROJECT_SOURCE_DIR}/${src} PROPERTIES COMPILE_OPTIONS "${level_options}"
          COMPILE_DEFINITIONS FPK_ISA_X86_V${level})
      endforeach()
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
