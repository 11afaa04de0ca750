cmake_minimum_required(VERSION 3.20)
project(fillerpack VERSION 0.3.0 LANGUAGES C CXX)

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

add_subdirectory(lib)
add_subdirectory(capi)
add_subdirectory(tools)
include(cmake/install.cmake)

if(FPK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
