find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB FPK_TEST_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
# Fuzz targets and fault drivers are programs of their own (tests/fuzz/tests.cmake, tests/fault/tests.cmake).
list(FILTER FPK_TEST_SOURCES EXCLUDE REGEX "/tests/(fuzz|fault)/")
add_executable(fpk_tests ${FPK_TEST_SOURCES})
target_link_libraries(fpk_tests PRIVATE fillerpack_core GTest::gtest_main)
target_include_directories(fpk_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(fpk_tests PRIVATE FPK_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
                           FPK_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(fpk_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

add_executable(fpk_golden golden_tool.cpp)
target_link_libraries(fpk_golden PRIVATE fillerpack_core)
target_include_directories(fpk_golden PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(fpk_golden PRIVATE FPK_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# Each area owns its own test list.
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
