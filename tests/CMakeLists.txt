find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB FPK_TEST_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
add_executable(fpk_tests ${FPK_TEST_SOURCES})
target_link_libraries(fpk_tests PRIVATE fillerpack_core GTest::gtest_main)
target_include_directories(fpk_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(fpk_tests PRIVATE FPK_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
gtest_discover_tests(fpk_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

add_test(NAME capi_c_smoke COMMAND fpk_capi_smoke ${PROJECT_SOURCE_DIR}/examples/quick_cubes.scene)
add_executable(fpk_capi_smoke capi/capi_smoke.c)
target_link_libraries(fpk_capi_smoke PRIVATE fillerpack)
set_target_properties(fpk_capi_smoke PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)

add_executable(fpk_golden golden_tool.cpp)
target_link_libraries(fpk_golden PRIVATE fillerpack_core)
target_include_directories(fpk_golden PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# The README's example command, as a test: it must run to completion and print the packing fraction.
add_test(NAME cli_quick_example COMMAND fillerpack_cli run ${PROJECT_SOURCE_DIR}/examples/quick_cubes.scene --steps 400)
set_tests_properties(cli_quick_example PROPERTIES PASS_REGULAR_EXPRESSION "packing fraction xi = 0\\.[0-9]+ \\+- ")
add_test(NAME cli_bad_scene_is_reported COMMAND fillerpack_cli run ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_key.scene)
set_tests_properties(cli_bad_scene_is_reported PROPERTIES WILL_FAIL OFF PASS_REGULAR_EXPRESSION "bad_key.scene:3: key 'kapa': unknown key")
