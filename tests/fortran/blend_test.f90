! Fortran host test of blends through the fillerpack module (tools/fortran/fillerpack.f90).
!
! usage: fpk_fortran_blend SCENE_FILE
!   SCENE_FILE  tests/data/blend.scene
!
! 1. Builds the glass-bead blend of tests/data/blend.scene through the setup calls (a log-normal, median 1,
!    geometric standard deviation 1.35, in 1500 bodies at p* = 1), runs 40 steps, and checks that the scene file
!    gives the same sample and the same state hash after 40 steps.
! 2. Samples a laser-diffraction table (4 edges, 3 percents) into 2000 bodies: the classes hold every body,
!    their given volume shares sum to 1, the Kolmogorov-Smirnov distance is below 0.06.
! 3. A table whose percents sum to 90 is FPK_ERR_INVALID with a message that says so.
! Any failure ends with error stop (nonzero exit status).
program blend_test
  use, intrinsic :: iso_c_binding, only: c_int, c_int32_t, c_int64_t, c_double, c_ptr, c_associated
  use fillerpack
  use fpk_test_checks
  implicit none

  character(len=4096) :: scene_path
  integer :: length, arg_status
  integer(c_int) :: status
  type(c_ptr) :: built, loaded, sim
  integer(c_int32_t) :: type, templ, component
  integer(c_int64_t) :: hash_built, hash_loaded
  real(c_double), parameter :: log_normal(2) = [1.0_c_double, 1.35_c_double]
  ! 4 bin edges, then 3 bin percents
  real(c_double), parameter :: table(7) = [0.5_c_double, 0.8_c_double, 1.2_c_double, 2.0_c_double, &
                                           20.0_c_double, 50.0_c_double, 30.0_c_double]
  real(c_double), parameter :: short_table(7) = [0.5_c_double, 0.8_c_double, 1.2_c_double, 2.0_c_double, &
                                                 20.0_c_double, 50.0_c_double, 20.0_c_double]
  character(len=:), allocatable :: message

  call check(command_argument_count() == 1, "usage: fpk_fortran_blend SCENE_FILE")
  call get_command_argument(1, scene_path, length, arg_status)
  call check(arg_status == 0, "argument 1 (scene file) missing or too long")
  call check(fpk_abi_version() == FPK_BINDINGS_ABI_VERSION, "fpk_abi_version() differs from the bindings'")

  ! ---- 1. the blend by setup calls and from the scene file ----
  built = blend_of(FPK_PSD_LOG_NORMAL, log_normal, 1500_c_int64_t)
  call check_status(fpk_sim_run(built, 40_c_int64_t), "fpk_sim_run (built blend)")
  call check_sample(built, 1500_c_int64_t, "built blend")
  call check_status(fpk_sim_state_hash(built, hash_built), "fpk_sim_state_hash (built blend)")
  call check_status(fpk_sim_from_scene_f(trim(scene_path), loaded), "fpk_sim_from_scene " // trim(scene_path))
  call check_sample(loaded, 1500_c_int64_t, "scene blend")
  call check_status(fpk_sim_run(loaded, 40_c_int64_t), "fpk_sim_run (scene blend)")
  call check_status(fpk_sim_state_hash(loaded, hash_loaded), "fpk_sim_state_hash (scene blend)")
  write (*, '(a)') "blend: built " // fpk_hash_hex(hash_built) // ", scene " // fpk_hash_hex(hash_loaded)
  call check(hash_built == hash_loaded, "the blend built by setup calls and the scene's differ after 40 steps")
  call fpk_sim_destroy(built)
  call fpk_sim_destroy(loaded)

  ! ---- 2. a laser-diffraction table ----
  sim = blend_of(FPK_PSD_TABLE, table, 2000_c_int64_t)
  call check_status(fpk_sim_start(sim), "fpk_sim_start (table)")
  call check_sample(sim, 2000_c_int64_t, "table")
  call fpk_sim_destroy(sim)

  ! ---- 3. misuse: percents that do not sum to 100 ----
  call check_status(fpk_sim_create(sim), "fpk_sim_create")
  call check_status(fpk_sim_add_sphere_type_f(sim, "glass", 1.0_c_double, 1.0_c_double, 1.0_c_double, type), &
                    "fpk_sim_add_sphere_type")
  call check_status(fpk_sim_add_sphere_template(sim, type, templ), "fpk_sim_add_sphere_template")
  status = fpk_sim_add_component_f(sim, "beads", templ, FPK_PSD_TABLE, short_table, 1.0_c_double, 0.0_c_double, &
                                   0.0_c_double, component)
  message = fpk_last_error_message()
  write (*, '(a)') "table summing to 90: " // fpk_status_name(status) // ": " // message
  call check(status == FPK_ERR_INVALID, "a table summing to 90 was not FPK_ERR_INVALID")
  call check(index(message, "sum to 90") > 0, "the message does not name the table's sum")
  call fpk_sim_destroy(sim)
  deallocate (message)  ! main-program variables are saved: free it, or LeakSanitizer reports it
  write (*, '(a)') "Fortran host: blend checks passed"

contains

  ! A one-type sphere blend of one component sampled into `bodies` bodies, set up as tests/data/blend.scene.
  function blend_of(form, psd, bodies) result(sim)
    integer(c_int32_t), intent(in) :: form
    real(c_double), intent(in) :: psd(:)
    integer(c_int64_t), intent(in) :: bodies
    type(c_ptr) :: sim
    integer(c_int32_t) :: type, templ, component
    call check_status(fpk_sim_create(sim), "fpk_sim_create")
    call check(c_associated(sim), "fpk_sim_create gave NULL")
    call check_status(fpk_sim_add_sphere_type_f(sim, "glass", 1.0_c_double, 1.0_c_double, 1.0_c_double, type), &
                      "fpk_sim_add_sphere_type")
    call check_status(fpk_sim_add_sphere_template(sim, type, templ), "fpk_sim_add_sphere_template")
    call check_status(fpk_sim_add_component_f(sim, "beads", templ, form, psd, 1.0_c_double, 0.0_c_double, &
                                              0.0_c_double, component), "fpk_sim_add_component")
    call check(component == 0_c_int32_t, "the first component is not 0")
    call check_status(fpk_sim_set_blend(sim, bodies, 0_c_int32_t, 0.005_c_double, 0.005_c_double, 0_c_int32_t, &
                                        0.1_c_double), "fpk_sim_set_blend")
    call check_status(fpk_sim_set_cutoff(sim, FPK_CUTOFF_PER_PAIR, 0.0_c_double), "fpk_sim_set_cutoff")
    call check_status(fpk_sim_set_timestep(sim, 0.002_c_double), "fpk_sim_set_timestep")
    call check_status(fpk_sim_set_pressure_star(sim, 1.0_c_double), "fpk_sim_set_pressure_star")
    call check_status(fpk_sim_set_seed(sim, 11_c_int64_t), "fpk_sim_set_seed")
  end function blend_of

  ! Component 0's classes hold every body, their given shares sum to 1, the sample is close to the distribution
  ! (the C host test's bounds: the distance counts a fine tail raised beyond the 0.5 % asked).
  subroutine check_sample(sim, bodies, what)
    type(c_ptr), intent(in) :: sim
    integer(c_int64_t), intent(in) :: bodies
    character(len=*), intent(in) :: what
    integer(c_int64_t) :: classes, k, n, total, nb, ns
    integer(c_int32_t) :: class_templ
    real(c_double) :: d, asked, given, given_sum, fine, coarse, ks, share
    call check_status(fpk_sim_component_class_count(sim, 0_c_int32_t, classes), what // ": class count")
    call check(classes >= 3_c_int64_t, what // ": fewer than 3 size classes")
    total = 0
    given_sum = 0.0_c_double
    do k = 0, classes - 1
      call check_status(fpk_sim_component_class(sim, 0_c_int32_t, k, d, n, asked, given, class_templ), &
                        what // ": fpk_sim_component_class")
      call check(d > 0.0_c_double .and. asked >= 0.0_c_double .and. given >= 0.0_c_double, &
                 what // ": a class with a size or share out of range")
      call check((n == 0_c_int64_t) .eqv. (class_templ < 0_c_int32_t), what // ": a class template and count disagree")
      total = total + n
      given_sum = given_sum + given
    end do
    call check_status(fpk_sim_component_sample(sim, 0_c_int32_t, fine, coarse, ks, share), &
                      what // ": fpk_sim_component_sample")
    write (*, '(a, i0, a, i0, a, f0.4, a, f0.4, a, f0.4)') what // ": ", classes, " classes, ", total, &
        " bodies, fine tail ", fine, ", coarse tail ", coarse, ", KS ", ks
    call check(total == bodies, what // ": the classes do not hold every body")
    call check(abs(given_sum - 1.0_c_double) < 1.0e-12_c_double, what // ": the given shares do not sum to 1")
    call check(fine >= 0.005_c_double - 1.0e-15_c_double .and. coarse >= 0.0_c_double, what // ": tails out of range")
    call check(ks < 0.06_c_double, what // ": the sample is far from the distribution")
    call check(abs(share - 1.0_c_double) < 1.0e-12_c_double, what // ": one component's share is not 1")
    call check_status(fpk_sim_counts(sim, nb, ns), what // ": fpk_sim_counts")
    call check(nb == bodies, what // ": fpk_sim_counts disagrees with the classes")
  end subroutine check_sample


end program blend_test
