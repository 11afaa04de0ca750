# C ABI tests: C99 host programs against the shared library.
foreach(name host misuse error_map)
  add_executable(fpk_capi_${name} ${CMAKE_CURRENT_LIST_DIR}/${name}_test.c)
  target_link_libraries(fpk_capi_${name} PRIVATE fillerpack m)
  set_target_properties(fpk_capi_${name} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
endforeach()
add_test(NAME host_c COMMAND fpk_capi_host ${PROJECT_SOURCE_DIR}/tests/golden/hosts_100steps.hash
         ${PROJECT_SOURCE_DIR}/tests/data/hosts.scene)
add_test(NAME capi_misuse COMMAND fpk_capi_misuse ${PROJECT_SOURCE_DIR}/tests/data/hosts.scene)
add_test(NAME capi_error_map COMMAND fpk_capi_error_map ${PROJECT_SOURCE_DIR}/tests/data/bad_key.scene)
set_tests_properties(capi_misuse PROPERTIES ENVIRONMENT "FPK_TEST_TMPDIR=${CMAKE_CURRENT_BINARY_DIR}")

# The README's C example, as shipped in examples/c/minimal.c.
add_executable(fpk_example_c_minimal ${PROJECT_SOURCE_DIR}/examples/c/minimal.c)
target_link_libraries(fpk_example_c_minimal PRIVATE fillerpack)
set_target_properties(fpk_example_c_minimal PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
add_test(NAME example_c_minimal COMMAND fpk_example_c_minimal)
set_tests_properties(example_c_minimal PROPERTIES PASS_REGULAR_EXPRESSION "xi = 0\\.[0-9]+, T = ")

# The shape library through the C ABI (fpk_sim_add_shape_template, fpk_sim_template_volumes).
add_executable(fpk_capi_shapes ${CMAKE_CURRENT_LIST_DIR}/shapes_test.c)
target_link_libraries(fpk_capi_shapes PRIVATE fillerpack m)
set_target_properties(fpk_capi_shapes PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
add_test(NAME capi_shapes COMMAND fpk_capi_shapes)

# Blends with size distributions through the C ABI, against the same blend from a scene file.
add_executable(fpk_capi_blend ${CMAKE_CURRENT_LIST_DIR}/blend_test.c)
target_link_libraries(fpk_capi_blend PRIVATE fillerpack m)
set_target_properties(fpk_capi_blend PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
add_test(NAME capi_blend COMMAND fpk_capi_blend ${PROJECT_SOURCE_DIR}/tests/data/blend.scene)
