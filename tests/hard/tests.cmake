# Hard cases: each runs `fillerpack run` for a few hundred to a thousand steps and checks either the
# finished summary or the designed error message. Outcomes, dt and wall times: docs/robustness.md. The scenes'
# own `steps` are the full-length versions.
set(FPK_HARD ${CMAKE_CURRENT_LIST_DIR})
set(FPK_HARD_WORK ${CMAKE_CURRENT_BINARY_DIR}/hard_work)
file(MAKE_DIRECTORY ${FPK_HARD_WORK})
# "Finished": the summary printed a packing fraction (a collapsing soft-sphere start may overshoot past 1).
set(FPK_HARD_DONE "packing fraction xi = [0-9]+\\.[0-9]+ \\+- ")
set(FPK_HARD_BOX "the box \\(side [0-9.]+\\) has shrunk below twice the largest cutoff [0-9.]+; use a larger tau_p or more bodies")

# fpk_hard_case(NAME STEPS REGEX): runs tests/hard/NAME.scene, checkpoints every 200 steps into the work dir.
function(fpk_hard_case name steps regex)
  add_test(NAME hard_${name} COMMAND fillerpack_cli run ${FPK_HARD}/${name}.scene --steps ${steps} --no-thermo
           --no-trajectory -q -o ${FPK_HARD_WORK}/${name} --checkpoint-every 200 WORKING_DIRECTORY ${FPK_HARD_WORK})
  set_tests_properties(hard_${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}" TIMEOUT 120)
endfunction()

fpk_hard_case(cubes_n12_p20 1500 "${FPK_HARD_DONE}")
fpk_hard_case(cubes_n48_p20 300 "${FPK_HARD_DONE}")
fpk_hard_case(cubes_n100_p20 200 "${FPK_HARD_DONE}")
fpk_hard_case(cubes_n200_p20 100 "${FPK_HARD_DONE}")
fpk_hard_case(cubes_n400_p20 50 "${FPK_HARD_DONE}")
fpk_hard_case(spheres_n12_p10 6500 "step 6128: ${FPK_HARD_BOX}.*last good checkpoint: .*spheres_n12_p10.ckpt \\(step 6000\\)")
fpk_hard_case(spheres_n48_p10 16500 "step 16179: ${FPK_HARD_BOX}")
fpk_hard_case(spheres_n100_p10 300 "${FPK_HARD_DONE}")
fpk_hard_case(spheres_n200_p10 300 "${FPK_HARD_DONE}")
fpk_hard_case(spheres_n400_p10 200 "${FPK_HARD_DONE}")
fpk_hard_case(spheres_6to1 300 "${FPK_HARD_DONE}")
fpk_hard_case(cube_sphere_10to1_big_spheres 300 "${FPK_HARD_DONE}")
fpk_hard_case(cube_sphere_10to1_small_spheres 300 "${FPK_HARD_DONE}")
fpk_hard_case(overlap_spheres 1100 "start-up relaxation: 1000 steps at constant volume.*${FPK_HARD_DONE}")
fpk_hard_case(overlap_cubes 300 "start-up relaxation \\(before step 1\\), ramp step [0-9]+ of 1000: fixed-point overflow.*use a larger lattice_spacing or box")
fpk_hard_case(compress_xi005_p25 1100 "compression: target pressure ramped geometrically from p\\* 0\\.[0-9]+ to 25 over 20000 steps.*${FPK_HARD_DONE}")
fpk_hard_case(tau_p_small 100 "fixed-point overflow at step 16: .*use a smaller time step, a larger tau_p, or a start without overlaps")
fpk_hard_case(tau_p_large 1100 "start-up relaxation: 1000 steps.*${FPK_HARD_DONE}")
fpk_hard_case(single_body 7000 "step 6765: ${FPK_HARD_BOX}.*last good checkpoint")
fpk_hard_case(single_body_nvt 300 "${FPK_HARD_DONE}")
fpk_hard_case(box_barely 300 "${FPK_HARD_DONE}")

# Finished cases whose temperatures (4 error bars + 3%) and, at constant pressure after the compression ramp,
# p* (4 error bars + 2%) must sit on the target. The compressions ramp for 20000 steps (20 tau_p); the summary
# averages over the second half of the 40000.
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  foreach(name box_barely tau_p_large)
    add_test(NAME hard_targets_${name} COMMAND ${Python3_EXECUTABLE} ${FPK_HARD}/check_targets.py
             $<TARGET_FILE:fillerpack_cli> ${FPK_HARD}/${name}.scene ${FPK_HARD_WORK}/targets_${name} 1500)
    set_tests_properties(hard_targets_${name} PROPERTIES PASS_REGULAR_EXPRESSION "targets: ok" TIMEOUT 120)
  endforeach()
  foreach(name cubes_n12_p20 compress_xi005_p25 spheres_n100_p10)
    add_test(NAME hard_targets_${name} COMMAND ${Python3_EXECUTABLE} ${FPK_HARD}/check_targets.py
             $<TARGET_FILE:fillerpack_cli> ${FPK_HARD}/${name}.scene ${FPK_HARD_WORK}/targets_${name} 40000 --pressure)
    set_tests_properties(hard_targets_${name} PROPERTIES PASS_REGULAR_EXPRESSION "targets: ok" TIMEOUT 600)
  endforeach()
endif()
