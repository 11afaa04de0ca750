! Fortran 2008 bindings of the fillerpack C ABI (capi/fillerpack.h, FPK_ABI_VERSION 1).
!
! Two layers:
!   * bind(C) interfaces with exactly the C names and argument passing of capi/fillerpack.h. They can be
!     called directly; strings passed to them must end in c_null_char (use fpk_c_string).
!   * Fortran-friendly wrappers with an _f suffix (or a distinct name) for every function that takes or
!     returns a C string, plus a few helpers (fpk_hash_hex, fpk_status_name, fpk_c_to_fortran).
!
! Type mapping:
!   fpk_status (a C enum)          -> integer(c_int)      (status codes: FPK_OK, FPK_ERR_* below)
!   int32_t                        -> integer(c_int32_t)
!   int64_t                        -> integer(c_int64_t)
!   uint64_t                       -> integer(c_int64_t)  Fortran has no unsigned integers: the same 64 bits,
!                                     values >= 2**63 read as negative numbers. For seeds pass the two's
!                                     complement value; fpk_hash_hex prints a state hash as the unsigned
!                                     16-digit hex string the C and C++ code print.
!   double                         -> real(c_double)
!   const char*                    -> character(kind=c_char) :: s(*), null terminated
!   fpk_sim* / const fpk_sim*      -> type(c_ptr), value
!   fpk_sim** out                  -> type(c_ptr), intent(out)
!   T* out (scalar result)         -> the Fortran type, intent(out) (passed by reference)
!   const T* / T* buffers          -> explicit arrays (*) with the length in elements as a separate argument
!   pointers that may be NULL      -> type(c_ptr), value (pass c_null_ptr or c_loc(x)); the one exception is
!                                     fpk_sim_run_with_progress's `done`, taken by reference (always given)
!   fpk_progress_fn                -> type(c_funptr), value: c_funloc of a bind(C) function with the
!                                     interface fpk_progress_fn below, or c_null_funptr
module fillerpack
  use, intrinsic :: iso_c_binding, only: c_int, c_int32_t, c_int64_t, c_double, c_char, c_ptr, c_funptr, &
                                         c_null_char, c_associated, c_f_pointer, c_size_t
  implicit none
  private

  ! ---- version of the header these bindings were written against ----
  integer(c_int32_t), parameter, public :: FPK_VERSION_MAJOR = 0
  integer(c_int32_t), parameter, public :: FPK_VERSION_MINOR = 3
  integer(c_int32_t), parameter, public :: FPK_VERSION_PATCH = 0
  ! FPK_ABI_VERSION of the header. Fortran names are case-insensitive, so the C macro's name would clash with
  ! the function fpk_abi_version(): compare fpk_abi_version() with FPK_BINDINGS_ABI_VERSION instead.
  integer(c_int32_t), parameter, public :: FPK_BINDINGS_ABI_VERSION = 1

  ! ---- status codes (enum fpk_status; pinned values) ----
  integer(c_int), parameter, public :: FPK_OK = 0
  integer(c_int), parameter, public :: FPK_ERR_NULL = 1
  integer(c_int), parameter, public :: FPK_ERR_INVALID = 2
  integer(c_int), parameter, public :: FPK_ERR_IO = 3
  integer(c_int), parameter, public :: FPK_ERR_NUMERIC = 4
  integer(c_int), parameter, public :: FPK_ERR_BUFFER_SIZE = 5
  integer(c_int), parameter, public :: FPK_ERR_STATE = 6
  integer(c_int), parameter, public :: FPK_CANCELLED = 7
  integer(c_int), parameter, public :: FPK_ERR_INTERNAL = 99

  ! ---- fpk_sim_set_cutoff modes and fpk_sim_set_integrator values ----
  integer(c_int32_t), parameter, public :: FPK_CUTOFF_GLOBAL = 0
  integer(c_int32_t), parameter, public :: FPK_CUTOFF_PER_PAIR = 1
  real(c_double), parameter, public :: FPK_SKIN_AUTO = -1.0_c_double  ! fpk_sim_set_skin: the timed skin
  integer(c_int32_t), parameter, public :: FPK_INTEGRATOR_NO_SQUISH = 0
  integer(c_int32_t), parameter, public :: FPK_INTEGRATOR_FINCHAM = 1
  ! ---- fpk_sim_set_volume_convention values ----
  integer(c_int32_t), parameter, public :: FPK_VOLUME_HULL = 0
  integer(c_int32_t), parameter, public :: FPK_VOLUME_UNION = 1
  ! ---- fpk_sim_set_compression modes ----
  integer(c_int32_t), parameter, public :: FPK_COMPRESSION_OFF = 0
  integer(c_int32_t), parameter, public :: FPK_COMPRESSION_AUTO = 1
  integer(c_int32_t), parameter, public :: FPK_COMPRESSION_RAMP = 2
  ! ---- fpk_sim_add_component size-distribution forms; psd(:) holds, by form: ----
  integer(c_int32_t), parameter, public :: FPK_PSD_LOG_NORMAL = 0   ! median, geometric standard deviation
  integer(c_int32_t), parameter, public :: FPK_PSD_ROSIN_RAMMLER = 1  ! characteristic size d', spread n
  integer(c_int32_t), parameter, public :: FPK_PSD_POWER_LAW = 2    ! d_min, d_max, exponent q
  integer(c_int32_t), parameter, public :: FPK_PSD_QUANTILES_LOG_NORMAL = 3     ! d10, d50, d90 (fitted)
  integer(c_int32_t), parameter, public :: FPK_PSD_QUANTILES_ROSIN_RAMMLER = 4  ! d10, d50, d90 (fitted)
  integer(c_int32_t), parameter, public :: FPK_PSD_TABLE = 5  ! n + 1 edges, then n percents (2n + 1 values)

  public :: fpk_progress_fn
  public :: fpk_version, fpk_abi_version, fpk_last_error
  public :: fpk_sim_create, fpk_sim_from_scene, fpk_sim_from_checkpoint, fpk_sim_destroy
  public :: fpk_sim_add_sphere_type, fpk_sim_add_sphere_template, fpk_sim_add_cube_template, fpk_sim_add_template
  public :: fpk_sim_add_shape_template, fpk_sim_add_shape_template_f, fpk_sim_template_volumes
  public :: fpk_sim_add_bodies, fpk_sim_place_on_lattice, fpk_sim_set_box, fpk_sim_set_exponent
  public :: fpk_sim_set_temperature, fpk_sim_set_kappa, fpk_sim_set_pressure_star, fpk_sim_set_beta_pressure
  public :: fpk_sim_set_constant_volume, fpk_sim_set_timestep, fpk_sim_set_tau_p, fpk_sim_set_seed
  public :: fpk_sim_set_cutoff, fpk_sim_set_integrator, fpk_sim_set_skin, fpk_sim_set_threads, fpk_sim_start
  public :: fpk_sim_set_volume_convention
  public :: fpk_sim_set_compression
  public :: fpk_sim_add_component, fpk_sim_add_component_f, fpk_sim_set_blend
  public :: fpk_sim_component_count, fpk_sim_component_class_count, fpk_sim_component_class, fpk_sim_component_sample
  public :: fpk_sim_run, fpk_sim_run_with_progress
  public :: fpk_sim_counts, fpk_sim_get_centres, fpk_sim_get_orientations, fpk_sim_get_momenta
  public :: fpk_sim_get_angular_momenta, fpk_sim_get_sphere_positions, fpk_sim_get_body_templates
  public :: fpk_sim_step, fpk_sim_volume, fpk_sim_packing_fraction, fpk_sim_pressure_star
  public :: fpk_sim_beta_pressure, fpk_sim_temperature, fpk_sim_state_hash, fpk_sim_save_checkpoint
  ! Fortran-friendly wrappers and helpers
  public :: fpk_c_string, fpk_c_to_fortran, fpk_version_string, fpk_last_error_message
  public :: fpk_sim_from_scene_f, fpk_sim_from_checkpoint_f, fpk_sim_add_sphere_type_f
  public :: fpk_sim_save_checkpoint_f, fpk_hash_hex, fpk_status_name

  abstract interface
    ! typedef int32_t (*fpk_progress_fn)(int64_t step, void* user);
    ! Called every `every` steps with the number of completed steps; return nonzero to stop the run.
    function fpk_progress_fn(step, user) bind(C) result(stop_run)
      import :: c_int32_t, c_int64_t, c_ptr
      integer(c_int64_t), value :: step
      type(c_ptr), value :: user
      integer(c_int32_t) :: stop_run
    end function fpk_progress_fn
  end interface

  interface
    ! const char* fpk_version(void);
    function fpk_version() bind(C, name="fpk_version") result(s)
      import :: c_ptr
      type(c_ptr) :: s
    end function fpk_version

    ! int32_t fpk_abi_version(void);
    function fpk_abi_version() bind(C, name="fpk_abi_version") result(v)
      import :: c_int32_t
      integer(c_int32_t) :: v
    end function fpk_abi_version

    ! const char* fpk_last_error(void);
    function fpk_last_error() bind(C, name="fpk_last_error") result(s)
      import :: c_ptr
      type(c_ptr) :: s
    end function fpk_last_error

    ! ---- creation ----
    ! fpk_status fpk_sim_create(fpk_sim** out);
    function fpk_sim_create(out) bind(C, name="fpk_sim_create") result(status)
      import :: c_int, c_ptr
      type(c_ptr), intent(out) :: out
      integer(c_int) :: status
    end function fpk_sim_create

    ! fpk_status fpk_sim_from_scene(const char* path, fpk_sim** out);
    function fpk_sim_from_scene(path, out) bind(C, name="fpk_sim_from_scene") result(status)
      import :: c_int, c_ptr, c_char
      character(kind=c_char), intent(in) :: path(*)
      type(c_ptr), intent(out) :: out
      integer(c_int) :: status
    end function fpk_sim_from_scene

    ! fpk_status fpk_sim_from_checkpoint(const char* path, int32_t threads, fpk_sim** out);
    function fpk_sim_from_checkpoint(path, threads, out) bind(C, name="fpk_sim_from_checkpoint") result(status)
      import :: c_int, c_int32_t, c_ptr, c_char
      character(kind=c_char), intent(in) :: path(*)
      integer(c_int32_t), value :: threads
      type(c_ptr), intent(out) :: out
      integer(c_int) :: status
    end function fpk_sim_from_checkpoint

    ! void fpk_sim_destroy(fpk_sim* sim);
    subroutine fpk_sim_destroy(sim) bind(C, name="fpk_sim_destroy")
      import :: c_ptr
      type(c_ptr), value :: sim
    end subroutine fpk_sim_destroy

    ! ---- setup (before start) ----
    ! fpk_status fpk_sim_add_sphere_type(fpk_sim* sim, const char* name, double sigma, double epsilon,
    !                                    double mass, int32_t* type);
    function fpk_sim_add_sphere_type(sim, name, sigma, epsilon, mass, type) &
        bind(C, name="fpk_sim_add_sphere_type") result(status)
      import :: c_int, c_int32_t, c_ptr, c_char, c_double
      type(c_ptr), value :: sim
      character(kind=c_char), intent(in) :: name(*)
      real(c_double), value :: sigma, epsilon, mass
      integer(c_int32_t), intent(out) :: type
      integer(c_int) :: status
    end function fpk_sim_add_sphere_type

    ! fpk_status fpk_sim_add_sphere_template(fpk_sim* sim, int32_t type, int32_t* templ);
    function fpk_sim_add_sphere_template(sim, type, templ) bind(C, name="fpk_sim_add_sphere_template") &
        result(status)
      import :: c_int, c_int32_t, c_ptr
      type(c_ptr), value :: sim
      integer(c_int32_t), value :: type
      integer(c_int32_t), intent(out) :: templ
      integer(c_int) :: status
    end function fpk_sim_add_sphere_template

    ! fpk_status fpk_sim_add_cube_template(fpk_sim* sim, int32_t type, int32_t per_edge, int32_t hollow,
    !                                      double spacing, int32_t* templ);
    function fpk_sim_add_cube_template(sim, type, per_edge, hollow, spacing, templ) &
        bind(C, name="fpk_sim_add_cube_template") result(status)
      import :: c_int, c_int32_t, c_ptr, c_double
      type(c_ptr), value :: sim
      integer(c_int32_t), value :: type, per_edge, hollow
      real(c_double), value :: spacing
      integer(c_int32_t), intent(out) :: templ
      integer(c_int) :: status
    end function fpk_sim_add_cube_template

    ! fpk_status fpk_sim_add_shape_template(fpk_sim* sim, const char* shape, int32_t type, int32_t k,
    !                                       double spacing, int32_t* templ);
    function fpk_sim_add_shape_template(sim, shape, type, k, spacing, templ) &
        bind(C, name="fpk_sim_add_shape_template") result(status)
      import :: c_int, c_int32_t, c_ptr, c_double, c_char
      type(c_ptr), value :: sim
      character(kind=c_char), intent(in) :: shape(*)
      integer(c_int32_t), value :: type, k
      real(c_double), value :: spacing
      integer(c_int32_t), intent(out) :: templ
      integer(c_int) :: status
    end function fpk_sim_add_shape_template

    ! fpk_status fpk_sim_add_template(fpk_sim* sim, int64_t n_spheres, const double* positions,
    !                                 const int32_t* types, double particle_volume, int32_t* templ);
    ! positions: 3*n_spheres doubles (xyz per sphere, e.g. a real(c_double) :: positions(3, n_spheres)).
    function fpk_sim_add_template(sim, n_spheres, positions, types, particle_volume, templ) &
        bind(C, name="fpk_sim_add_template") result(status)
      import :: c_int, c_int32_t, c_int64_t, c_ptr, c_double
      type(c_ptr), value :: sim
      integer(c_int64_t), value :: n_spheres
      real(c_double), intent(in) :: positions(*)
      integer(c_int32_t), intent(in) :: types(*)
      real(c_double), value :: particle_volume
      integer(c_int32_t), intent(out) :: templ
      integer(c_int) :: status
    end function fpk_sim_add_template

    ! fpk_status fpk_sim_add_bodies(fpk_sim* sim, int32_t templ, int64_t count, const double* centres,
    !                               const double* orientations);
    ! orientations may be NULL (identity): pass c_null_ptr, or c_loc(q) of a contiguous target q(4, count).
    function fpk_sim_add_bodies(sim, templ, count, centres, orientations) bind(C, name="fpk_sim_add_bodies") &
        result(status)
      import :: c_int, c_int32_t, c_int64_t, c_ptr, c_double
      type(c_ptr), value :: sim
      integer(c_int32_t), value :: templ
      integer(c_int64_t), value :: count
      real(c_double), intent(in) :: centres(*)
      type(c_ptr), value :: orientations
      integer(c_int) :: status
    end function fpk_sim_add_bodies

    ! fpk_status fpk_sim_place_on_lattice(fpk_sim* sim, const int64_t* counts, int64_t n_templates,
    !                                     double spacing, int32_t random_orientations);
    function fpk_sim_place_on_lattice(sim, counts, n_templates, spacing, random_orientations) &
        bind(C, name="fpk_sim_place_on_lattice") result(status)
      import :: c_int, c_int32_t, c_int64_t, c_ptr, c_double
      type(c_ptr), value :: sim
      integer(c_int64_t), intent(in) :: counts(*)
      integer(c_int64_t), value :: n_templates
      real(c_double), value :: spacing
      integer(c_int32_t), value :: random_orientations
      integer(c_int) :: status
    end function fpk_sim_place_on_lattice

    ! ---- blends of fillers with size distributions (setup; docs/scene-format.md, "Blends") ----
    ! fpk_status fpk_sim_add_component(fpk_sim* sim, const char* name, int32_t templ, int32_t psd_form,
    !                                  const double* psd, int64_t psd_len, double volume_fraction,
    !                                  double mass_fraction, double density, int32_t* component);
    ! psd_form: FPK_PSD_*; psd: psd_len values. Give volume_fraction or mass_fraction (with density), the other 0.
    function fpk_sim_add_component(sim, name, templ, psd_form, psd, psd_len, volume_fraction, mass_fraction, &
                                   density, component) bind(C, name="fpk_sim_add_component") result(status)
      import :: c_int, c_int32_t, c_int64_t, c_ptr, c_char, c_double
      type(c_ptr), value :: sim
      character(kind=c_char), intent(in) :: name(*)
      integer(c_int32_t), value :: templ, psd_form
      real(c_double), intent(in) :: psd(*)
      integer(c_int64_t), value :: psd_len
      real(c_double), value :: volume_fraction, mass_fraction, density
      integer(c_int32_t), intent(out) :: component
      integer(c_int) :: status
    end function fpk_sim_add_component

    ! fpk_status fpk_sim_set_blend(fpk_sim* sim, int64_t bodies, int32_t classes, double fine_tail,
    !                              double coarse_tail, int32_t keep_fine_tail, double start_packing_fraction);
    ! classes 0 = auto; tails 0..0.2 (the scene defaults are 0.005); start_packing_fraction 0 = 0.1.
    function fpk_sim_set_blend(sim, bodies, classes, fine_tail, coarse_tail, keep_fine_tail, &
                               start_packing_fraction) bind(C, name="fpk_sim_set_blend") result(status)
      import :: c_int, c_int32_t, c_int64_t, c_ptr, c_double
      type(c_ptr), value :: sim
      integer(c_int64_t), value :: bodies
      integer(c_int32_t), value :: classes
      real(c_double), value :: fine_tail, coarse_tail
      integer(c_int32_t), value :: keep_fine_tail
      real(c_double), value :: start_packing_fraction
      integer(c_int) :: status
    end function fpk_sim_set_blend

    ! fpk_status fpk_sim_component_count(const fpk_sim* sim, int32_t* components);
    function fpk_sim_component_count(sim, components) bind(C, name="fpk_sim_component_count") result(status)
      import :: c_int, c_int32_t, c_ptr
      type(c_ptr), value :: sim
      integer(c_int32_t), intent(out) :: components
      integer(c_int) :: status
    end function fpk_sim_component_count

    ! fpk_status fpk_sim_component_class_count(const fpk_sim* sim, int32_t component, int64_t* classes);
    ! After start; component and class indices are 0-based, as in C.
    function fpk_sim_component_class_count(sim, component, classes) &
        bind(C, name="fpk_sim_component_class_count") result(status)
      import :: c_int, c_int32_t, c_int64_t, c_ptr
      type(c_ptr), value :: sim
      integer(c_int32_t), value :: component
      integer(c_int64_t), intent(out) :: classes
      integer(c_int) :: status
    end function fpk_sim_component_class_count

    ! fpk_status fpk_sim_component_class(const fpk_sim* sim, int32_t component, int64_t cls, double* diameter,
    !                                    int64_t* bodies, double* share_asked, double* share_given,
    !                                    int32_t* templ);
    ! templ is -1 for a class that rounded to no body.
    function fpk_sim_component_class(sim, component, cls, diameter, bodies, share_asked, share_given, templ) &
        bind(C, name="fpk_sim_component_class") result(status)
      import :: c_int, c_int32_t, c_int64_t, c_ptr, c_double
      type(c_ptr), value :: sim
      integer(c_int32_t), value :: component
      integer(c_int64_t), value :: cls
      real(c_double), intent(out) :: diameter
      integer(c_int64_t), intent(out) :: bodies
      real(c_double), intent(out) :: share_asked, share_given
      integer(c_int32_t), intent(out) :: templ
      integer(c_int) :: status
    end function fpk_sim_component_class

    ! fpk_status fpk_sim_component_sample(const fpk_sim* sim, int32_t component, double* fine_tail,
    !                                     double* coarse_tail, double* ks_distance, double* volume_share);
    function fpk_sim_component_sample(sim, component, fine_tail, coarse_tail, ks_distance, volume_share) &
        bind(C, name="fpk_sim_component_sample") result(status)
      import :: c_int, c_int32_t, c_ptr, c_double
      type(c_ptr), value :: sim
      integer(c_int32_t), value :: component
      real(c_double), intent(out) :: fine_tail, coarse_tail, ks_distance, volume_share
      integer(c_int) :: status
    end function fpk_sim_component_sample

    ! fpk_status fpk_sim_set_box(fpk_sim* sim, double side);
    function fpk_sim_set_box(sim, side) bind(C, name="fpk_sim_set_box") result(status)
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: sim
      real(c_double), value :: side
      integer(c_int) :: status
    end function fpk_sim_set_box

    ! fpk_status fpk_sim_set_exponent(fpk_sim* sim, int32_t n);
    function fpk_sim_set_exponent(sim, n) bind(C, name="fpk_sim_set_exponent") result(status)
      import :: c_int, c_int32_t, c_ptr
      type(c_ptr), value :: sim
      integer(c_int32_t), value :: n
      integer(c_int) :: status
    end function fpk_sim_set_exponent

    ! fpk_status fpk_sim_set_temperature(fpk_sim* sim, double kT);
    function fpk_sim_set_temperature(sim, kT) bind(C, name="fpk_sim_set_temperature") result(status)
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: sim
      real(c_double), value :: kT
      integer(c_int) :: status
    end function fpk_sim_set_temperature

    ! fpk_status fpk_sim_set_kappa(fpk_sim* sim, double kappa);
    function fpk_sim_set_kappa(sim, kappa) bind(C, name="fpk_sim_set_kappa") result(status)
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: sim
      real(c_double), value :: kappa
      integer(c_int) :: status
    end function fpk_sim_set_kappa

    ! fpk_status fpk_sim_set_pressure_star(fpk_sim* sim, double p_star);
    function fpk_sim_set_pressure_star(sim, p_star) bind(C, name="fpk_sim_set_pressure_star") result(status)
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: sim
      real(c_double), value :: p_star
      integer(c_int) :: status
    end function fpk_sim_set_pressure_star

    ! fpk_status fpk_sim_set_beta_pressure(fpk_sim* sim, double beta_p);
    function fpk_sim_set_beta_pressure(sim, beta_p) bind(C, name="fpk_sim_set_beta_pressure") result(status)
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: sim
      real(c_double), value :: beta_p
      integer(c_int) :: status
    end function fpk_sim_set_beta_pressure

    ! fpk_status fpk_sim_set_constant_volume(fpk_sim* sim);
    function fpk_sim_set_constant_volume(sim) bind(C, name="fpk_sim_set_constant_volume") result(status)
      import :: c_int, c_ptr
      type(c_ptr), value :: sim
      integer(c_int) :: status
    end function fpk_sim_set_constant_volume

    ! fpk_status fpk_sim_set_timestep(fpk_sim* sim, double dt);
    function fpk_sim_set_timestep(sim, dt) bind(C, name="fpk_sim_set_timestep") result(status)
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: sim
      real(c_double), value :: dt
      integer(c_int) :: status
    end function fpk_sim_set_timestep

    ! fpk_status fpk_sim_set_tau_p(fpk_sim* sim, double tau_p);
    function fpk_sim_set_tau_p(sim, tau_p) bind(C, name="fpk_sim_set_tau_p") result(status)
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: sim
      real(c_double), value :: tau_p
      integer(c_int) :: status
    end function fpk_sim_set_tau_p

    ! fpk_status fpk_sim_set_seed(fpk_sim* sim, uint64_t seed);
    ! uint64_t as integer(c_int64_t): seeds >= 2**63 are passed as their two's complement (negative) value.
    function fpk_sim_set_seed(sim, seed) bind(C, name="fpk_sim_set_seed") result(status)
      import :: c_int, c_int64_t, c_ptr
      type(c_ptr), value :: sim
      integer(c_int64_t), value :: seed
      integer(c_int) :: status
    end function fpk_sim_set_seed

    ! fpk_status fpk_sim_set_cutoff(fpk_sim* sim, int32_t mode, double r_cut);   mode: FPK_CUTOFF_*
    function fpk_sim_set_cutoff(sim, mode, r_cut) bind(C, name="fpk_sim_set_cutoff") result(status)
      import :: c_int, c_int32_t, c_ptr, c_double
      type(c_ptr), value :: sim
      integer(c_int32_t), value :: mode
      real(c_double), value :: r_cut
      integer(c_int) :: status
    end function fpk_sim_set_cutoff

    ! fpk_status fpk_sim_set_integrator(fpk_sim* sim, int32_t integrator);   integrator: FPK_INTEGRATOR_*
    function fpk_sim_set_integrator(sim, integrator) bind(C, name="fpk_sim_set_integrator") result(status)
      import :: c_int, c_int32_t, c_ptr
      type(c_ptr), value :: sim
      integer(c_int32_t), value :: integrator
      integer(c_int) :: status
    end function fpk_sim_set_integrator

    ! fpk_status fpk_sim_set_volume_convention(fpk_sim* sim, int32_t convention);   convention: FPK_VOLUME_*
    function fpk_sim_set_volume_convention(sim, convention) bind(C, name="fpk_sim_set_volume_convention") &
        result(status)
      import :: c_int, c_int32_t, c_ptr
      type(c_ptr), value :: sim
      integer(c_int32_t), value :: convention
      integer(c_int) :: status
    end function fpk_sim_set_volume_convention
    ! fpk_status fpk_sim_set_compression(fpk_sim* sim, int32_t mode, int64_t steps);   mode: FPK_COMPRESSION_*
    function fpk_sim_set_compression(sim, mode, steps) bind(C, name="fpk_sim_set_compression") result(status)
      import :: c_int, c_int32_t, c_int64_t, c_ptr
      type(c_ptr), value :: sim
      integer(c_int32_t), value :: mode
      integer(c_int64_t), value :: steps
      integer(c_int) :: status
    end function fpk_sim_set_compression

    ! fpk_status fpk_sim_set_skin(fpk_sim* sim, double skin);
    function fpk_sim_set_skin(sim, skin) bind(C, name="fpk_sim_set_skin") result(status)
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: sim
      real(c_double), value :: skin
      integer(c_int) :: status
    end function fpk_sim_set_skin

    ! fpk_status fpk_sim_set_threads(fpk_sim* sim, int32_t threads);
    function fpk_sim_set_threads(sim, threads) bind(C, name="fpk_sim_set_threads") result(status)
      import :: c_int, c_int32_t, c_ptr
      type(c_ptr), value :: sim
      integer(c_int32_t), value :: threads
      integer(c_int) :: status
    end function fpk_sim_set_threads

    ! fpk_status fpk_sim_start(fpk_sim* sim);
    function fpk_sim_start(sim) bind(C, name="fpk_sim_start") result(status)
      import :: c_int, c_ptr
      type(c_ptr), value :: sim
      integer(c_int) :: status
    end function fpk_sim_start

    ! ---- running ----
    ! fpk_status fpk_sim_run(fpk_sim* sim, int64_t steps);
    function fpk_sim_run(sim, steps) bind(C, name="fpk_sim_run") result(status)
      import :: c_int, c_int64_t, c_ptr
      type(c_ptr), value :: sim
      integer(c_int64_t), value :: steps
      integer(c_int) :: status
    end function fpk_sim_run

    ! fpk_status fpk_sim_run_with_progress(fpk_sim* sim, int64_t steps, int64_t every,
    !                                      fpk_progress_fn progress, void* user, int64_t* done);
    ! progress: c_funloc(f) of a bind(C) function with interface fpk_progress_fn, or c_null_funptr.
    ! user: passed through to progress (c_loc(x) or c_null_ptr). done: always passed from Fortran.
    function fpk_sim_run_with_progress(sim, steps, every, progress, user, done) &
        bind(C, name="fpk_sim_run_with_progress") result(status)
      import :: c_int, c_int64_t, c_ptr, c_funptr
      type(c_ptr), value :: sim
      integer(c_int64_t), value :: steps, every
      type(c_funptr), value :: progress
      type(c_ptr), value :: user
      integer(c_int64_t), intent(out) :: done
      integer(c_int) :: status
    end function fpk_sim_run_with_progress

    ! ---- state (len is the buffer length in elements) ----
    ! fpk_status fpk_sim_counts(const fpk_sim* sim, int64_t* bodies, int64_t* spheres);
    function fpk_sim_counts(sim, bodies, spheres) bind(C, name="fpk_sim_counts") result(status)
      import :: c_int, c_int64_t, c_ptr
      type(c_ptr), value :: sim
      integer(c_int64_t), intent(out) :: bodies, spheres
      integer(c_int) :: status
    end function fpk_sim_counts

    ! fpk_status fpk_sim_get_centres(const fpk_sim* sim, double* xyz, int64_t len);   3 per body
    function fpk_sim_get_centres(sim, xyz, len) bind(C, name="fpk_sim_get_centres") result(status)
      import :: c_int, c_int64_t, c_ptr, c_double
      type(c_ptr), value :: sim
      real(c_double), intent(inout) :: xyz(*)
      integer(c_int64_t), value :: len
      integer(c_int) :: status
    end function fpk_sim_get_centres

    ! fpk_status fpk_sim_get_orientations(const fpk_sim* sim, double* wxyz, int64_t len);   4 per body
    function fpk_sim_get_orientations(sim, wxyz, len) bind(C, name="fpk_sim_get_orientations") result(status)
      import :: c_int, c_int64_t, c_ptr, c_double
      type(c_ptr), value :: sim
      real(c_double), intent(inout) :: wxyz(*)
      integer(c_int64_t), value :: len
      integer(c_int) :: status
    end function fpk_sim_get_orientations

    ! fpk_status fpk_sim_get_momenta(const fpk_sim* sim, double* xyz, int64_t len);   3 per body
    function fpk_sim_get_momenta(sim, xyz, len) bind(C, name="fpk_sim_get_momenta") result(status)
      import :: c_int, c_int64_t, c_ptr, c_double
      type(c_ptr), value :: sim
      real(c_double), intent(inout) :: xyz(*)
      integer(c_int64_t), value :: len
      integer(c_int) :: status
    end function fpk_sim_get_momenta

    ! fpk_status fpk_sim_get_angular_momenta(const fpk_sim* sim, double* xyz, int64_t len);   3 per body
    function fpk_sim_get_angular_momenta(sim, xyz, len) bind(C, name="fpk_sim_get_angular_momenta") &
        result(status)
      import :: c_int, c_int64_t, c_ptr, c_double
      type(c_ptr), value :: sim
      real(c_double), intent(inout) :: xyz(*)
      integer(c_int64_t), value :: len
      integer(c_int) :: status
    end function fpk_sim_get_angular_momenta

    ! fpk_status fpk_sim_get_sphere_positions(const fpk_sim* sim, double* xyz, int64_t len);   3 per sphere
    function fpk_sim_get_sphere_positions(sim, xyz, len) bind(C, name="fpk_sim_get_sphere_positions") &
        result(status)
      import :: c_int, c_int64_t, c_ptr, c_double
      type(c_ptr), value :: sim
      real(c_double), intent(inout) :: xyz(*)
      integer(c_int64_t), value :: len
      integer(c_int) :: status
    end function fpk_sim_get_sphere_positions

    ! fpk_status fpk_sim_get_body_templates(const fpk_sim* sim, int32_t* templ, int64_t len);   1 per body
    function fpk_sim_get_body_templates(sim, templ, len) bind(C, name="fpk_sim_get_body_templates") &
        result(status)
      import :: c_int, c_int32_t, c_int64_t, c_ptr
      type(c_ptr), value :: sim
      integer(c_int32_t), intent(inout) :: templ(*)
      integer(c_int64_t), value :: len
      integer(c_int) :: status
    end function fpk_sim_get_body_templates

    ! ---- observables (after start) ----
    ! fpk_status fpk_sim_step(const fpk_sim* sim, int64_t* step);
    function fpk_sim_step(sim, step) bind(C, name="fpk_sim_step") result(status)
      import :: c_int, c_int64_t, c_ptr
      type(c_ptr), value :: sim
      integer(c_int64_t), intent(out) :: step
      integer(c_int) :: status
    end function fpk_sim_step

    ! fpk_status fpk_sim_volume(const fpk_sim* sim, double* volume);
    function fpk_sim_volume(sim, volume) bind(C, name="fpk_sim_volume") result(status)
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: volume
      integer(c_int) :: status
    end function fpk_sim_volume

    ! fpk_status fpk_sim_packing_fraction(const fpk_sim* sim, double* xi);
    function fpk_sim_packing_fraction(sim, xi) bind(C, name="fpk_sim_packing_fraction") result(status)
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: xi
      integer(c_int) :: status
    end function fpk_sim_packing_fraction

    ! fpk_status fpk_sim_pressure_star(const fpk_sim* sim, double* p_star);
    function fpk_sim_pressure_star(sim, p_star) bind(C, name="fpk_sim_pressure_star") result(status)
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: p_star
      integer(c_int) :: status
    end function fpk_sim_pressure_star

    ! fpk_status fpk_sim_beta_pressure(const fpk_sim* sim, double* beta_p);
    function fpk_sim_beta_pressure(sim, beta_p) bind(C, name="fpk_sim_beta_pressure") result(status)
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: beta_p
      integer(c_int) :: status
    end function fpk_sim_beta_pressure

    ! fpk_status fpk_sim_template_volumes(const fpk_sim* sim, int32_t templ, double* hull, double* union_volume);
    function fpk_sim_template_volumes(sim, templ, hull, union_volume) &
        bind(C, name="fpk_sim_template_volumes") result(status)
      import :: c_int, c_int32_t, c_ptr, c_double
      type(c_ptr), value :: sim
      integer(c_int32_t), value :: templ
      real(c_double), intent(out) :: hull, union_volume
      integer(c_int) :: status
    end function fpk_sim_template_volumes

    ! fpk_status fpk_sim_temperature(const fpk_sim* sim, double* t_trans, double* t_rot);   t_rot NaN if none
    function fpk_sim_temperature(sim, t_trans, t_rot) bind(C, name="fpk_sim_temperature") result(status)
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: t_trans, t_rot
      integer(c_int) :: status
    end function fpk_sim_temperature

    ! fpk_status fpk_sim_state_hash(const fpk_sim* sim, uint64_t* hash);
    ! uint64_t as integer(c_int64_t) (same bits); print it with fpk_hash_hex.
    function fpk_sim_state_hash(sim, hash) bind(C, name="fpk_sim_state_hash") result(status)
      import :: c_int, c_int64_t, c_ptr
      type(c_ptr), value :: sim
      integer(c_int64_t), intent(out) :: hash
      integer(c_int) :: status
    end function fpk_sim_state_hash

    ! ---- files ----
    ! fpk_status fpk_sim_save_checkpoint(const fpk_sim* sim, const char* path);
    function fpk_sim_save_checkpoint(sim, path) bind(C, name="fpk_sim_save_checkpoint") result(status)
      import :: c_int, c_ptr, c_char
      type(c_ptr), value :: sim
      character(kind=c_char), intent(in) :: path(*)
      integer(c_int) :: status
    end function fpk_sim_save_checkpoint

    ! size_t strlen(const char*), to convert the library's C strings
    function c_strlen(s) bind(C, name="strlen") result(n)
      import :: c_ptr, c_size_t
      type(c_ptr), value :: s
      integer(c_size_t) :: n
    end function c_strlen
  end interface

contains

  ! A Fortran string as a null-terminated C string; trailing blanks (Fortran padding) are removed.
  pure function fpk_c_string(s) result(c)
    character(len=*), intent(in) :: s
    character(kind=c_char, len=:), allocatable :: c
    c = trim(s) // c_null_char
  end function fpk_c_string

  ! A copy of a null-terminated C string as a Fortran string ("" for a NULL pointer).
  function fpk_c_to_fortran(p) result(s)
    type(c_ptr), intent(in) :: p
    character(len=:), allocatable :: s
    character(kind=c_char), pointer :: chars(:)
    integer :: i, n
    if (.not. c_associated(p)) then
      s = ""
      return
    end if
    n = int(c_strlen(p))
    call c_f_pointer(p, chars, [n])
    allocate(character(len=n) :: s)
    do i = 1, n
      s(i:i) = chars(i)
    end do
  end function fpk_c_to_fortran

  ! fpk_version() as a Fortran string: "MAJOR.MINOR.PATCH" of the library actually loaded.
  function fpk_version_string() result(s)
    character(len=:), allocatable :: s
    s = fpk_c_to_fortran(fpk_version())
  end function fpk_version_string

  ! fpk_last_error() as a Fortran string: "" after a successful call.
  function fpk_last_error_message() result(s)
    character(len=:), allocatable :: s
    s = fpk_c_to_fortran(fpk_last_error())
  end function fpk_last_error_message

  function fpk_sim_from_scene_f(path, sim) result(status)
    character(len=*), intent(in) :: path
    type(c_ptr), intent(out) :: sim
    integer(c_int) :: status
    status = fpk_sim_from_scene(fpk_c_string(path), sim)
  end function fpk_sim_from_scene_f

  function fpk_sim_from_checkpoint_f(path, threads, sim) result(status)
    character(len=*), intent(in) :: path
    integer(c_int32_t), intent(in) :: threads
    type(c_ptr), intent(out) :: sim
    integer(c_int) :: status
    status = fpk_sim_from_checkpoint(fpk_c_string(path), threads, sim)
  end function fpk_sim_from_checkpoint_f

  function fpk_sim_add_shape_template_f(sim, shape, type, k, spacing, templ) result(status)
    type(c_ptr), intent(in) :: sim
    character(len=*), intent(in) :: shape
    integer(c_int32_t), intent(in) :: type, k
    real(c_double), intent(in) :: spacing
    integer(c_int32_t), intent(out) :: templ
    integer(c_int) :: status
    status = fpk_sim_add_shape_template(sim, fpk_c_string(shape), type, k, spacing, templ)
  end function fpk_sim_add_shape_template_f

  function fpk_sim_add_sphere_type_f(sim, name, sigma, epsilon, mass, type) result(status)
    type(c_ptr), intent(in) :: sim
    character(len=*), intent(in) :: name
    real(c_double), intent(in) :: sigma, epsilon, mass
    integer(c_int32_t), intent(out) :: type
    integer(c_int) :: status
    status = fpk_sim_add_sphere_type(sim, fpk_c_string(name), sigma, epsilon, mass, type)
  end function fpk_sim_add_sphere_type_f

  ! fpk_sim_add_component with a Fortran string name and an assumed-shape psd (its length is size(psd)).
  function fpk_sim_add_component_f(sim, name, templ, psd_form, psd, volume_fraction, mass_fraction, density, &
                                   component) result(status)
    type(c_ptr), intent(in) :: sim
    character(len=*), intent(in) :: name
    integer(c_int32_t), intent(in) :: templ, psd_form
    real(c_double), intent(in) :: psd(:)
    real(c_double), intent(in) :: volume_fraction, mass_fraction, density
    integer(c_int32_t), intent(out) :: component
    integer(c_int) :: status
    real(c_double) :: values(max(size(psd), 1))  ! contiguous, and never zero-length (an address C can read)
    values = 0.0_c_double
    values(1:size(psd)) = psd
    status = fpk_sim_add_component(sim, fpk_c_string(name), templ, psd_form, values, int(size(psd), c_int64_t), &
                                   volume_fraction, mass_fraction, density, component)
  end function fpk_sim_add_component_f

  function fpk_sim_save_checkpoint_f(sim, path) result(status)
    type(c_ptr), intent(in) :: sim
    character(len=*), intent(in) :: path
    integer(c_int) :: status
    status = fpk_sim_save_checkpoint(sim, fpk_c_string(path))
  end function fpk_sim_save_checkpoint_f

  ! A uint64_t held in an integer(c_int64_t) as 16 lowercase hex digits, as C prints it with %016llx.
  ! Works on the bits (ibits), so values >= 2**63, which read negative in Fortran, print correctly.
  pure function fpk_hash_hex(h) result(s)
    integer(c_int64_t), intent(in) :: h
    character(len=16) :: s
    character(len=16), parameter :: digits = "0123456789abcdef"
    integer :: i, d
    do i = 1, 16
      d = int(ibits(h, 4 * (16 - i), 4))
      s(i:i) = digits(d + 1:d + 1)
    end do
  end function fpk_hash_hex

  ! The C name of a status code, e.g. "FPK_ERR_BUFFER_SIZE".
  pure function fpk_status_name(status) result(s)
    integer(c_int), intent(in) :: status
    character(len=:), allocatable :: s
    select case (status)
    case (FPK_OK)
      s = "FPK_OK"
    case (FPK_ERR_NULL)
      s = "FPK_ERR_NULL"
    case (FPK_ERR_INVALID)
      s = "FPK_ERR_INVALID"
    case (FPK_ERR_IO)
      s = "FPK_ERR_IO"
    case (FPK_ERR_NUMERIC)
      s = "FPK_ERR_NUMERIC"
    case (FPK_ERR_BUFFER_SIZE)
      s = "FPK_ERR_BUFFER_SIZE"
    case (FPK_ERR_STATE)
      s = "FPK_ERR_STATE"
    case (FPK_CANCELLED)
      s = "FPK_CANCELLED"
    case (FPK_ERR_INTERNAL)
      s = "FPK_ERR_INTERNAL"
    case default
      s = "unknown fpk_status"
    end select
  end function fpk_status_name

end module fillerpack
