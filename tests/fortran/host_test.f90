! Fortran host test of the C ABI through the fillerpack module (tools/fortran/fillerpack.f90).
!
! usage: fpk_fortran_host GOLDEN_HASH_FILE SCENE_FILE
!   GOLDEN_HASH_FILE  tests/golden/hosts_100steps.hash
!   SCENE_FILE        tests/data/hosts.scene
!
! 1. Builds the scene of tests/data/hosts.scene through the setup calls, runs 100 steps with a Fortran
!    progress callback (every 10 steps: 10 calls, steps 10, 20, ..., 100) and compares the state hash with
!    the golden one.
! 2. Loads the scene file with fpk_sim_from_scene, runs 100 steps and compares its hash with the golden one.
! 3. Reads the body centres (finite, inside [0, box) with box = volume**(1/3)), and checks that a buffer one
!    element too short gives FPK_ERR_BUFFER_SIZE and a message.
! Any failure ends with error stop (nonzero exit status).
module host_test_support
  use, intrinsic :: iso_c_binding, only: c_int, c_int32_t, c_int64_t, c_ptr, c_associated, c_f_pointer
  use fpk_test_checks
  implicit none
  private
  public :: progress_log, on_progress, check_status, check

  ! What the progress callback saw; passed to it as the user pointer.
  type, public :: progress_log
    integer :: calls = 0
    integer(c_int64_t) :: last_step = -1
    logical :: in_order = .true.
  end type progress_log

contains

  ! fpk_progress_fn: counts the calls and checks the steps come 10, 20, 30, ...
  function on_progress(step, user) bind(C) result(stop_run)
    integer(c_int64_t), value :: step
    type(c_ptr), value :: user
    integer(c_int32_t) :: stop_run
    type(progress_log), pointer :: seen
    stop_run = 0_c_int32_t
    if (.not. c_associated(user)) then
      stop_run = 1_c_int32_t  ! no log to write to: stop the run, the test then fails on the status
      return
    end if
    call c_f_pointer(user, seen)
    seen%calls = seen%calls + 1
    if (step /= 10_c_int64_t * int(seen%calls, c_int64_t)) seen%in_order = .false.
    seen%last_step = step
  end function on_progress


end module host_test_support

program host_test
  use, intrinsic :: iso_c_binding, only: c_int, c_int32_t, c_int64_t, c_double, c_ptr, c_null_ptr, &
                                         c_associated, c_funloc, c_loc
  use, intrinsic :: ieee_arithmetic, only: ieee_is_finite
  use fillerpack
  use host_test_support
  implicit none

  character(len=4096) :: golden_path, scene_path
  character(len=64) :: golden_line
  character(len=16) :: golden, hex_built, hex_scene
  integer :: length, arg_status, unit, io, i
  integer(c_int) :: status
  type(c_ptr) :: sim, scene_sim
  integer(c_int32_t) :: type_c, type_s, templ_cube, templ_sphere
  integer(c_int64_t) :: counts(2), done, step, bodies, spheres, hash_built, hash_scene, n
  real(c_double) :: volume, box, xi
  real(c_double), allocatable :: centres(:)
  type(progress_log), target :: seen

  ! ---- arguments: the golden hash file and the scene file ----
  call check(command_argument_count() == 2, "usage: fpk_fortran_host GOLDEN_HASH_FILE SCENE_FILE")
  call get_command_argument(1, golden_path, length, arg_status)
  call check(arg_status == 0, "argument 1 (golden hash file) missing or too long")
  call get_command_argument(2, scene_path, length, arg_status)
  call check(arg_status == 0, "argument 2 (scene file) missing or too long")

  open (newunit=unit, file=trim(golden_path), status="old", action="read", iostat=io)
  call check(io == 0, "cannot open the golden hash file " // trim(golden_path))
  read (unit, '(a)', iostat=io) golden_line
  call check(io == 0, "cannot read the golden hash file " // trim(golden_path))
  close (unit)
  golden_line = adjustl(golden_line)
  call check(len_trim(golden_line) == 16, "the golden hash is not 16 hex digits: '" // trim(golden_line) // "'")
  golden = golden_line(1:16)
  do i = 1, 16  ! the comparison is with lowercase hex
    if (golden(i:i) >= 'A' .and. golden(i:i) <= 'F') golden(i:i) = achar(iachar(golden(i:i)) + 32)
  end do
  call check(verify(golden, "0123456789abcdef") == 0, "the golden hash is not hex: '" // golden // "'")

  write (*, '(a)') "fillerpack " // fpk_version_string()
  call check(fpk_abi_version() == FPK_BINDINGS_ABI_VERSION, "fpk_abi_version() differs from the bindings'")

  ! ---- 1. the scene of tests/data/hosts.scene through the setup calls ----
  call check_status(fpk_sim_create(sim), "fpk_sim_create")
  call check(c_associated(sim), "fpk_sim_create gave NULL")
  call check_status(fpk_sim_add_sphere_type_f(sim, "c", 1.0_c_double, 1.0_c_double, 1.0_c_double, type_c), &
                    "fpk_sim_add_sphere_type c")
  call check_status(fpk_sim_add_sphere_type_f(sim, "s", 1.2_c_double, 1.0_c_double, 1.0_c_double, type_s), &
                    "fpk_sim_add_sphere_type s")
  call check(type_c == 0 .and. type_s == 1, "sphere type indices are not 0, 1")
  call check_status(fpk_sim_add_cube_template(sim, type_c, 3_c_int32_t, 1_c_int32_t, 0.0_c_double, templ_cube), &
                    "fpk_sim_add_cube_template")
  call check_status(fpk_sim_add_sphere_template(sim, type_s, templ_sphere), "fpk_sim_add_sphere_template")
  call check(templ_cube == 0 .and. templ_sphere == 1, "template indices are not 0, 1")
  call check_status(fpk_sim_set_exponent(sim, 12_c_int32_t), "fpk_sim_set_exponent")
  call check_status(fpk_sim_set_kappa(sim, 4.5_c_double), "fpk_sim_set_kappa")
  call check_status(fpk_sim_set_timestep(sim, 0.005_c_double), "fpk_sim_set_timestep")
  call check_status(fpk_sim_set_tau_p(sim, 5.0_c_double), "fpk_sim_set_tau_p")
  call check_status(fpk_sim_set_seed(sim, 7_c_int64_t), "fpk_sim_set_seed")
  call check_status(fpk_sim_set_pressure_star(sim, 2.0_c_double), "fpk_sim_set_pressure_star")
  counts = [8_c_int64_t, 8_c_int64_t]
  call check_status(fpk_sim_place_on_lattice(sim, counts, 2_c_int64_t, 0.0_c_double, 1_c_int32_t), &
                    "fpk_sim_place_on_lattice")

  done = -1
  status = fpk_sim_run_with_progress(sim, 100_c_int64_t, 10_c_int64_t, c_funloc(on_progress), c_loc(seen), done)
  call check_status(status, "fpk_sim_run_with_progress")
  write (*, '(a, i0, a, i0, a, i0)') "built scene: progress calls ", seen%calls, ", last step ", seen%last_step, &
                                     ", done ", done
  call check(seen%calls == 10, "the progress callback was not called 10 times")
  call check(seen%in_order, "the progress callback did not see steps 10, 20, ..., 100")
  call check(seen%last_step == 100_c_int64_t, "the last progress step is not 100")
  call check(done == 100_c_int64_t, "done is not 100")
  call check_status(fpk_sim_step(sim, step), "fpk_sim_step")
  call check(step == 100_c_int64_t, "fpk_sim_step is not 100")

  call check_status(fpk_sim_state_hash(sim, hash_built), "fpk_sim_state_hash")
  hex_built = fpk_hash_hex(hash_built)
  write (*, '(a)') "built scene: state hash " // hex_built // ", golden " // golden
  call check(hex_built == golden, "the built scene's hash differs from the golden hash")

  ! ---- 2. the same scene from the scene file ----
  call check_status(fpk_sim_from_scene_f(trim(scene_path), scene_sim), "fpk_sim_from_scene " // trim(scene_path))
  call check(c_associated(scene_sim), "fpk_sim_from_scene gave NULL")
  call check_status(fpk_sim_run(scene_sim, 100_c_int64_t), "fpk_sim_run (scene file)")
  call check_status(fpk_sim_state_hash(scene_sim, hash_scene), "fpk_sim_state_hash (scene file)")
  hex_scene = fpk_hash_hex(hash_scene)
  write (*, '(a)') "scene file:  state hash " // hex_scene // ", golden " // golden
  call check(hex_scene == golden, "the scene file's hash differs from the golden hash")
  call check(hash_scene == hash_built, "the two hashes differ")
  call fpk_sim_destroy(scene_sim)

  ! ---- 3. centres of the built scene ----
  call check_status(fpk_sim_counts(sim, bodies, spheres), "fpk_sim_counts")
  write (*, '(a, i0, a, i0)') "bodies ", bodies, ", spheres ", spheres
  call check(bodies == 16_c_int64_t, "not 16 bodies")
  call check(spheres == 8_c_int64_t * 26_c_int64_t + 8_c_int64_t, "not 8 x 26 + 8 spheres")
  call check_status(fpk_sim_volume(sim, volume), "fpk_sim_volume")
  call check(ieee_is_finite(volume) .and. volume > 0.0_c_double, "the volume is not finite and positive")
  box = volume**(1.0_c_double / 3.0_c_double)
  call check_status(fpk_sim_packing_fraction(sim, xi), "fpk_sim_packing_fraction")
  write (*, '(a, f0.6, a, f0.6, a, f0.6)') "volume ", volume, ", box ", box, ", packing fraction ", xi
  call check(xi > 0.0_c_double .and. xi < 1.0_c_double, "the packing fraction is not in (0, 1)")

  n = 3_c_int64_t * bodies
  allocate (centres(n))
  centres = -1.0_c_double
  call check_status(fpk_sim_get_centres(sim, centres, n), "fpk_sim_get_centres")
  call check(all(ieee_is_finite(centres)), "a centre is not finite")
  ! wrapped into [0, box); box comes back through a cube root, so allow its last bits
  call check(all(centres >= 0.0_c_double .and. centres < box * (1.0_c_double + 1.0e-12_c_double)), &
             "a centre is outside the box")
  write (*, '(a, i0, a, f0.6, a, f0.6, a)') "centres: ", n, " values in [", minval(centres), ", ", &
                                            maxval(centres), "]"

  ! a buffer one element too short
  status = fpk_sim_get_centres(sim, centres, n - 1_c_int64_t)
  write (*, '(a)') "short buffer: " // fpk_status_name(status) // ": " // fpk_last_error_message()
  call check(status == FPK_ERR_BUFFER_SIZE, "a too-small buffer did not give FPK_ERR_BUFFER_SIZE")
  call check(len(fpk_last_error_message()) > 0, "a too-small buffer gave no error message")

  deallocate (centres)  ! main-program variables are saved: free it, or LeakSanitizer reports it
  call fpk_sim_destroy(sim)
  call fpk_sim_destroy(c_null_ptr)  ! harmless no-op
  write (*, '(a)') "Fortran host: all checks passed"
end program host_test
