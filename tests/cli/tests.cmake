# Command-line tests of the fillerpack CLI (all fast: a few hundred steps of the quick example).
set(FPK_CLI_SCENE ${PROJECT_SOURCE_DIR}/examples/quick_cubes.scene)
set(FPK_CLI_WORK ${CMAKE_CURRENT_BINARY_DIR}/cli_work)
file(MAKE_DIRECTORY ${FPK_CLI_WORK})

# The README's example command, as a test: it must run to completion and print the packing fraction.
add_test(NAME cli_quick_example COMMAND fillerpack_cli run ${FPK_CLI_SCENE} --steps 400 WORKING_DIRECTORY ${FPK_CLI_WORK})
set_tests_properties(cli_quick_example PROPERTIES PASS_REGULAR_EXPRESSION "packing fraction xi = 0\\.[0-9]+ \\+- ")
add_test(NAME cli_bad_scene_is_reported COMMAND fillerpack_cli run ${CMAKE_CURRENT_LIST_DIR}/../data/bad_key.scene)
set_tests_properties(cli_bad_scene_is_reported PROPERTIES WILL_FAIL OFF PASS_REGULAR_EXPRESSION "bad_key.scene:3: key 'kapa': unknown key")

add_test(NAME cli_version COMMAND fillerpack_cli --version)
set_tests_properties(cli_version PROPERTIES PASS_REGULAR_EXPRESSION "^fillerpack [0-9]+\\.[0-9]+\\.[0-9]+\n$")
add_test(NAME cli_help COMMAND fillerpack_cli --help)
set_tests_properties(cli_help PROPERTIES PASS_REGULAR_EXPRESSION "usage: fillerpack <command>.*run SCENE.*check SCENE")
add_test(NAME cli_help_run COMMAND fillerpack_cli help run)
set_tests_properties(cli_help_run PROPERTIES PASS_REGULAR_EXPRESSION "usage: fillerpack run SCENE.*--checkpoint-every.*--resume")
add_test(NAME cli_run_help COMMAND fillerpack_cli run --help)
set_tests_properties(cli_run_help PROPERTIES PASS_REGULAR_EXPRESSION "usage: fillerpack run SCENE")
add_test(NAME cli_check_help COMMAND fillerpack_cli check --help)
set_tests_properties(cli_check_help PROPERTIES PASS_REGULAR_EXPRESSION "usage: fillerpack check SCENE")
# BH diameter of sigma = eps = kT = 1, n = 12: Gamma(11/12) = 1.05554..., the paper's 1 + gamma_E/12 = 1.04810...
add_test(NAME cli_check_prints_bh_diameter COMMAND fillerpack_cli check ${FPK_CLI_SCENE})
set_tests_properties(cli_check_prints_bh_diameter PROPERTIES PASS_REGULAR_EXPRESSION
  "valid.*BH diameter d = 1\\.05554[0-9] l \\(exact[^\n]*1\\.04810[0-9] l \\(paper.*cube side l = 3\\.0555[0-9]+ l.*r_c\\(s, s\\) = 2\\.11109[0-9] l.*per sphere.*memory.*fixed point")
# A real-units scene shows real units: the paper's sigma = 5 A gives d = 1.0555 x 1.2323 A = 1.3007 A.
add_test(NAME cli_check_real_units COMMAND fillerpack_cli check ${PROJECT_SOURCE_DIR}/examples/real_units_cubes.scene)
set_tests_properties(cli_check_real_units PROPERTIES PASS_REGULAR_EXPRESSION "valid \\(real units\\).*BH diameter d = 1\\.300[0-9]+ A \\(exact.*atm")

find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  foreach(t run_outputs resume interrupt initial_state)
    add_test(NAME cli_${t} COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/${t}_test.py
             $<TARGET_FILE:fillerpack_cli> ${FPK_CLI_SCENE} ${FPK_CLI_WORK}/${t})
    set_tests_properties(cli_${t} PROPERTIES TIMEOUT 60)
  endforeach()
  add_test(NAME cli_errors COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/errors_test.py
           $<TARGET_FILE:fillerpack_cli> ${FPK_CLI_SCENE} ${CMAKE_CURRENT_LIST_DIR}/../data/bad_key.scene
           ${FPK_CLI_WORK}/errors)
  set_tests_properties(cli_errors PROPERTIES TIMEOUT 60)
  add_test(NAME cli_blend_plan COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/blend_plan_test.py
           $<TARGET_FILE:fillerpack_cli> ${PROJECT_SOURCE_DIR}/tests/data/blend.scene ${FPK_CLI_SCENE}
           ${FPK_CLI_WORK}/blend_plan)
  set_tests_properties(cli_blend_plan PROPERTIES TIMEOUT 60)
else()
  message(STATUS "python3 not found: the scripted CLI tests (resume, interrupt, outputs, errors) are skipped")
endif()

# Every shipped example scene runs (a few steps, outputs off): the studies' scenes stay usable.
file(GLOB FPK_EXAMPLE_SCENES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.scene)
foreach(scene ${FPK_EXAMPLE_SCENES})
  get_filename_component(name ${scene} NAME_WE)
  add_test(NAME cli_example_${name} COMMAND fillerpack_cli run ${scene} --steps 20 --no-thermo --no-trajectory
           --no-checkpoint -q WORKING_DIRECTORY ${FPK_CLI_WORK})
  set_tests_properties(cli_example_${name} PROPERTIES PASS_REGULAR_EXPRESSION "packing fraction xi = 0\\.[0-9]+")
endforeach()

# The short validation against hard-sphere theory: exits nonzero when a criterion fails.
add_test(NAME validate_quick COMMAND fillerpack_cli validate --quick --threads 1 --csv ${FPK_CLI_WORK}/validation_quick.csv)
set_tests_properties(validate_quick PROPERTIES TIMEOUT 900 PASS_REGULAR_EXPRESSION "validation: every criterion holds")
add_test(NAME validate_help COMMAND fillerpack_cli help validate)
set_tests_properties(validate_help PROPERTIES PASS_REGULAR_EXPRESSION "usage: fillerpack validate.*--full")

# `fillerpack analyze`: a short run's trajectory, constructed trajectories with known answers, errors.
add_test(NAME cli_analyze_help COMMAND fillerpack_cli help analyze)
set_tests_properties(cli_analyze_help PROPERTIES PASS_REGULAR_EXPRESSION "usage: fillerpack analyze SCENE TRAJ.*--contact")
if(Python3_Interpreter_FOUND)
  add_test(NAME cli_analyze COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/analyze_test.py
           $<TARGET_FILE:fillerpack_cli> ${FPK_CLI_SCENE} ${FPK_CLI_WORK}/analyze)
  set_tests_properties(cli_analyze PROPERTIES TIMEOUT 60)
endif()

# Live cube <P2> in run, `fillerpack sweep` (two points in parallel, resume, interrupt, d/l, x:K).
add_test(NAME cli_sweep_help COMMAND fillerpack_cli help sweep)
set_tests_properties(cli_sweep_help PROPERTIES PASS_REGULAR_EXPRESSION "usage: fillerpack sweep SCENE --param NAME.*d/l.*--resume")
if(Python3_Interpreter_FOUND)
  foreach(t live_order sweep)
    add_test(NAME cli_${t} COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/${t}_test.py
             $<TARGET_FILE:fillerpack_cli> ${FPK_CLI_SCENE} ${FPK_CLI_WORK}/${t})
    set_tests_properties(cli_${t} PROPERTIES TIMEOUT 120)
  endforeach()
endif()
