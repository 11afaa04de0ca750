/* fillerpack C ABI (C99).
 *
 * Every call returns an fpk_status; on failure fpk_last_error() gives a thread-local message that names the
 * function and the bad argument. No C++ exception, abort or exit ever crosses this boundary; every pointer,
 * count and buffer length is checked.
 *
 * Life of a simulation:
 *   1. fpk_sim_create, then setup calls (sphere types, templates, bodies, box, parameters) in any order; or
 *      fpk_sim_from_scene / fpk_sim_from_checkpoint, which give a simulation that is already started.
 *   2. fpk_sim_start (or the first fpk_sim_run) validates the setup and freezes it. Setup calls after that
 *      return FPK_ERR_STATE; fpk_sim_set_threads works at any time (threads never change results).
 *   3. fpk_sim_run*, state and observable getters, checkpoints; fpk_sim_destroy.
 *
 * Units are the caller's reduced units: energy k_B T, the sphere types' length and mass units.
 * Vectors are packed xyz triples, quaternions (w, x, y, z) rotating the body's principal frame into the box
 * frame. Buffers are passed with their length in elements (doubles or int32s), never bytes. */
#ifndef FILLERPACK_H
#define FILLERPACK_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(__GNUC__)
#define FPK_API __attribute__((visibility("default")))
#else
#define FPK_API
#endif

#define FPK_VERSION_MAJOR 0
#define FPK_VERSION_MINOR 3
#define FPK_VERSION_PATCH 0
/* Bumped whenever a declaration here changes incompatibly. */
#define FPK_ABI_VERSION 1

/* Status codes: pinned values, never reused; more may be added later. */
typedef enum fpk_status {
  FPK_OK = 0,
  FPK_ERR_NULL = 1,        /* a required pointer argument is NULL */
  FPK_ERR_INVALID = 2,     /* an argument is out of range, NaN or inconsistent */
  FPK_ERR_IO = 3,          /* a file could not be read or written, or is corrupt */
  FPK_ERR_NUMERIC = 4,     /* the run stopped: fixed-point overflow, non-finite value */
  FPK_ERR_BUFFER_SIZE = 5, /* a caller buffer is too small; the message gives the needed length */
  FPK_ERR_STATE = 6,       /* a call out of order (setup after start, observables before start) */
  FPK_CANCELLED = 7,       /* the progress callback asked to stop; the state is consistent */
  FPK_ERR_INTERNAL = 99
} fpk_status;

/* Values for fpk_sim_set_cutoff and fpk_sim_set_integrator. */
#define FPK_CUTOFF_GLOBAL 0   /* one r_c for all pairs: r_cut, or 2 x the largest diameter if r_cut = 0 */
#define FPK_CUTOFF_PER_PAIR 1 /* r_c,ij = 2 d_ij */
#define FPK_INTEGRATOR_NO_SQUISH 0 /* velocity Verlet with NO_SQUISH rotation (default) */
#define FPK_INTEGRATOR_FINCHAM 1   /* the paper's leapfrog with Fincham's implicit quaternion step */
#define FPK_VOLUME_HULL 0  /* particle volume: the offset hull (docs/shapes.md; l^3 for a cube; the default) */
#define FPK_VOLUME_UNION 1 /* particle volume: the union of the spheres (docs/shapes.md) */
/* Values for fpk_sim_set_compression (docs/scene-format.md, key `compression`). */
#define FPK_COMPRESSION_OFF 0  /* the barostat targets p_eq from step 1 */
#define FPK_COMPRESSION_AUTO 1 /* ramp the target when the start pressure is below p_eq / 10 (default) */
#define FPK_COMPRESSION_RAMP 2 /* ramp the target whenever the start pressure is below p_eq */

/* Size-distribution forms for fpk_sim_add_component (docs/scene-format.md, "Blends"); sizes are
 * equivalent-volume sphere diameters in the internal length unit. psd[] holds, by form: */
#define FPK_PSD_LOG_NORMAL 0     /* median, geometric standard deviation (> 1) */
#define FPK_PSD_ROSIN_RAMMLER 1  /* characteristic size d' (63.2 % finer), spread n (0.2..50) */
#define FPK_PSD_POWER_LAW 2      /* d_min, d_max, exponent q (modified Andreasen / Gates-Gaudin-Schuhmann) */
#define FPK_PSD_QUANTILES_LOG_NORMAL 3    /* d10, d50, d90: a log-normal fitted to them */
#define FPK_PSD_QUANTILES_ROSIN_RAMMLER 4 /* d10, d50, d90: a Rosin-Rammler fitted to them */
#define FPK_PSD_TABLE 5  /* n + 1 increasing bin edges, then n bin percents summing to 100 +- 0.5 (psd_len 2n + 1) */

typedef struct fpk_sim fpk_sim; /* opaque */

/* Called every `every` steps with the number of completed steps of the simulation; return nonzero to stop. */
typedef int32_t (*fpk_progress_fn)(int64_t step, void* user);

FPK_API const char* fpk_version(void); /* "MAJOR.MINOR.PATCH" of the library actually loaded */
FPK_API int32_t fpk_abi_version(void); /* compare with FPK_ABI_VERSION */
FPK_API const char* fpk_last_error(void); /* "" after a successful call; valid until the next call */

/* ---- creation ---- */
FPK_API fpk_status fpk_sim_create(fpk_sim** out);
FPK_API fpk_status fpk_sim_from_scene(const char* path, fpk_sim** out);
/* threads <= 0 keeps the saved thread count. */
FPK_API fpk_status fpk_sim_from_checkpoint(const char* path, int32_t threads, fpk_sim** out);
/* Destroying NULL is a harmless no-op. */
FPK_API void fpk_sim_destroy(fpk_sim* sim);

/* ---- setup (before start) ---- */
/* A sphere type: phi(r) = epsilon (sigma / r)^n. Its index (0, 1, ...) goes to *type. */
FPK_API fpk_status fpk_sim_add_sphere_type(fpk_sim* sim, const char* name, double sigma, double epsilon,
                                           double mass, int32_t* type);
/* A free sphere of a type. Its template index goes to *templ. */
FPK_API fpk_status fpk_sim_add_sphere_template(fpk_sim* sim, int32_t type, int32_t* templ);
/* A cube of per_edge^3 sphere sites (hollow: surface only; per_edge 3 hollow is the paper's 26-sphere cube),
 * spacing a between neighbouring sites (0 = sigma (beta epsilon)^(1/n)). */
FPK_API fpk_status fpk_sim_add_cube_template(fpk_sim* sim, int32_t type, int32_t per_edge, int32_t hollow,
                                             double spacing, int32_t* templ);
/* One of the shape library's templates (docs/shapes.md), of one sphere type: shape is "rod" (k spheres in a
 * line, 2..1000), "platelet_square" (k x k, 2..100), "platelet_hex" (k rings around a centre sphere, 1..100),
 * "tetrahedron" or "octahedron" (surface lattice with k spheres per edge, 2..100); spacing a between
 * neighbouring sites (0 = sigma (beta epsilon)^(1/n)). Its particle volume is the offset hull (docs/shapes.md). */
FPK_API fpk_status fpk_sim_add_shape_template(fpk_sim* sim, const char* shape, int32_t type, int32_t k,
                                              double spacing, int32_t* templ);
/* Any rigid cluster: n_spheres positions (3 n_spheres doubles, any frame) and types. particle_volume is used for
 * packing fractions and p* (0 = unknown: packing fraction and p* then read NaN). */
FPK_API fpk_status fpk_sim_add_template(fpk_sim* sim, int64_t n_spheres, const double* positions,
                                        const int32_t* types, double particle_volume, int32_t* templ);
/* count bodies of a template at the given centres (3 count doubles) and orientations (4 count doubles, or NULL
 * for the identity). Momenta are drawn from Maxwell-Boltzmann at start, from the seed. Needs a box. */
FPK_API fpk_status fpk_sim_add_bodies(fpk_sim* sim, int32_t templ, int64_t count, const double* centres,
                                      const double* orientations);
/* Places all bodies: counts[k] bodies of template k (n_templates must equal the number of templates) on a
 * simple cubic lattice of the given spacing (0 = 2 x the largest particle), in a seeded random order, and sets
 * the box. Use either this or fpk_sim_add_bodies (mixing them is FPK_ERR_STATE); a second call replaces the first. */
FPK_API fpk_status fpk_sim_place_on_lattice(fpk_sim* sim, const int64_t* counts, int64_t n_templates,
                                            double spacing, int32_t random_orientations);
/* ---- blends of fillers with size distributions (setup; docs/scene-format.md, "Blends") ---- */
/* A component of the blend: the particle of template templ (defined above, at its sphere types' own size) with a
 * size distribution (psd_form, psd[0 .. psd_len)), its amount a volume fraction of the solids (mass_fraction 0)
 * or a mass fraction with the component's density (volume_fraction 0). Its index goes to *component. Template
 * templ itself gets no bodies: the blend's size classes get scaled copies of it. */
FPK_API fpk_status fpk_sim_add_component(fpk_sim* sim, const char* name, int32_t templ, int32_t psd_form,
                                         const double* psd, int64_t psd_len, double volume_fraction,
                                         double mass_fraction, double density, int32_t* component);
/* Samples the components into `bodies` bodies at start, in `classes` size classes per component (0 = auto),
 * leaving out the volume shares fine_tail and coarse_tail (0..0.2; the scene defaults are 0.005), raising the fine
 * cut when the bodies cannot hold the coarsest class unless keep_fine_tail; places them randomly at packing
 * fraction start_packing_fraction (0 = 0.1). A blend is its own start: fpk_sim_place_on_lattice and
 * fpk_sim_add_bodies are then FPK_ERR_STATE. Per-pair cutoffs are the caller's choice (fpk_sim_set_cutoff). */
FPK_API fpk_status fpk_sim_set_blend(fpk_sim* sim, int64_t bodies, int32_t classes, double fine_tail,
                                     double coarse_tail, int32_t keep_fine_tail, double start_packing_fraction);
/* After start (also for a scene's components, fpk_sim_from_scene): how many components were sampled. */
FPK_API fpk_status fpk_sim_component_count(const fpk_sim* sim, int32_t* components);
/* After start: component's sample. *classes: its number of size classes (finest first). */
FPK_API fpk_status fpk_sim_component_class_count(const fpk_sim* sim, int32_t component, int64_t* classes);
/* Class cls of a component: its bodies' size, their number, the volume share of the distribution asked for it,
 * the share the sample gives it, and the template its bodies use (-1 for a class that rounded to no body). The
 * classes' templates follow the caller's own (a blend built by these calls keeps the shape templates it was
 * given, a scene has none), so compare classes by size and count, not by template index. */
FPK_API fpk_status fpk_sim_component_class(const fpk_sim* sim, int32_t component, int64_t cls, double* diameter,
                                           int64_t* bodies, double* share_asked, double* share_given, int32_t* templ);
/* The volume shares of a component's distribution left out below and above its classes, the sample's
 * Kolmogorov-Smirnov distance to the distribution's volume CDF, and the component's volume share of the sample. */
FPK_API fpk_status fpk_sim_component_sample(const fpk_sim* sim, int32_t component, double* fine_tail,
                                            double* coarse_tail, double* ks_distance, double* volume_share);

FPK_API fpk_status fpk_sim_set_box(fpk_sim* sim, double side);
FPK_API fpk_status fpk_sim_set_exponent(fpk_sim* sim, int32_t n);        /* 6..400, default 12 */
FPK_API fpk_status fpk_sim_set_temperature(fpk_sim* sim, double kT);     /* k_B T_eq, default 1 */
FPK_API fpk_status fpk_sim_set_kappa(fpk_sim* sim, double kappa);        /* DPD friction, default 4.5 */
FPK_API fpk_status fpk_sim_set_pressure_star(fpk_sim* sim, double p_star); /* constant pressure at p* */
FPK_API fpk_status fpk_sim_set_beta_pressure(fpk_sim* sim, double beta_p); /* constant pressure at beta p */
FPK_API fpk_status fpk_sim_set_constant_volume(fpk_sim* sim);            /* the default */
FPK_API fpk_status fpk_sim_set_timestep(fpk_sim* sim, double dt);        /* default 0.005 */
FPK_API fpk_status fpk_sim_set_tau_p(fpk_sim* sim, double tau_p);        /* barostat time, default 5 */
FPK_API fpk_status fpk_sim_set_seed(fpk_sim* sim, uint64_t seed);        /* default 1 */
FPK_API fpk_status fpk_sim_set_cutoff(fpk_sim* sim, int32_t mode, double r_cut);
FPK_API fpk_status fpk_sim_set_integrator(fpk_sim* sim, int32_t integrator);
/* Verlet skin, default 0.3 (length); FPK_SKIN_AUTO: the fastest of 0.3 to 0.8 x the smallest contact length,
 * timed in the run's first steps and again after the volume changed by 30% (the scene's 'skin = auto'; the
 * skin never changes a result). */
#define FPK_SKIN_AUTO (-1.0)
FPK_API fpk_status fpk_sim_set_skin(fpk_sim* sim, double skin);
/* The particle-volume convention of every cube and shape template (FPK_VOLUME_HULL, the default, or
 * FPK_VOLUME_UNION), as the scene key 'volume = hull|union': it sets packing fractions and, for scenes with
 * shaped bodies, the size volumes of p*. Free spheres are pi d^3 / 6 either way; fpk_sim_add_template keeps the
 * particle_volume it is given. Setup only; applies to every template, whenever added. */
FPK_API fpk_status fpk_sim_set_volume_convention(fpk_sim* sim, int32_t convention);
/* Compression protocol of constant-pressure runs: the barostat's target pressure rises geometrically from the
 * start's pressure to p_eq over `steps` steps (0 = 20 tau_p / dt), decided at the first step. Default
 * FPK_COMPRESSION_AUTO, 0. steps must be 0 for FPK_COMPRESSION_OFF, and 0..10^15. */
FPK_API fpk_status fpk_sim_set_compression(fpk_sim* sim, int32_t mode, int64_t steps);
/* 1..1024; allowed at any time. */
FPK_API fpk_status fpk_sim_set_threads(fpk_sim* sim, int32_t threads);
/* Validates the setup, draws the initial momenta, computes the first forces; the setup is then frozen. */
FPK_API fpk_status fpk_sim_start(fpk_sim* sim);

/* ---- running ---- */
FPK_API fpk_status fpk_sim_run(fpk_sim* sim, int64_t steps);
/* As fpk_sim_run, calling progress every `every` steps (every >= 1; progress may be NULL); returns
 * FPK_CANCELLED when progress returns nonzero. *done (may be NULL) receives the steps actually run. */
FPK_API fpk_status fpk_sim_run_with_progress(fpk_sim* sim, int64_t steps, int64_t every,
                                             fpk_progress_fn progress, void* user, int64_t* done);

/* ---- state (after start; len is the buffer length in elements) ---- */
FPK_API fpk_status fpk_sim_counts(const fpk_sim* sim, int64_t* bodies, int64_t* spheres);
FPK_API fpk_status fpk_sim_get_centres(const fpk_sim* sim, double* xyz, int64_t len);      /* 3 per body */
FPK_API fpk_status fpk_sim_get_orientations(const fpk_sim* sim, double* wxyz, int64_t len); /* 4 per body */
FPK_API fpk_status fpk_sim_get_momenta(const fpk_sim* sim, double* xyz, int64_t len);      /* 3 per body */
/* Box-frame angular momenta, 3 per body (zero for free spheres). */
FPK_API fpk_status fpk_sim_get_angular_momenta(const fpk_sim* sim, double* xyz, int64_t len);
/* Sphere centres in body order, 3 per sphere, each body's spheres unwrapped around its wrapped centre. */
FPK_API fpk_status fpk_sim_get_sphere_positions(const fpk_sim* sim, double* xyz, int64_t len);
FPK_API fpk_status fpk_sim_get_body_templates(const fpk_sim* sim, int32_t* templ, int64_t len); /* 1 per body */
/* A template's particle volume by both conventions of docs/shapes.md, computed from its spheres and their BH
 * diameters: the offset hull (l^3 for a cube) and the union of the spheres (relative accuracy 1e-9 or better;
 * a one-sphere template gives pi d^3 / 6 for both). Costs up to seconds for templates of thousands of spheres. */
FPK_API fpk_status fpk_sim_template_volumes(const fpk_sim* sim, int32_t templ, double* hull, double* union_volume);

/* ---- observables (after start) ---- */
FPK_API fpk_status fpk_sim_step(const fpk_sim* sim, int64_t* step);
FPK_API fpk_status fpk_sim_volume(const fpk_sim* sim, double* volume);
FPK_API fpk_status fpk_sim_packing_fraction(const fpk_sim* sim, double* xi);
FPK_API fpk_status fpk_sim_pressure_star(const fpk_sim* sim, double* p_star); /* instantaneous p(t), reduced */
FPK_API fpk_status fpk_sim_beta_pressure(const fpk_sim* sim, double* beta_p); /* instantaneous beta p(t) */
FPK_API fpk_status fpk_sim_temperature(const fpk_sim* sim, double* t_trans, double* t_rot); /* t_rot NaN if none */
FPK_API fpk_status fpk_sim_state_hash(const fpk_sim* sim, uint64_t* hash);

/* ---- files ---- */
/* Written to path.tmp, then renamed: an existing checkpoint survives a failed write. */
FPK_API fpk_status fpk_sim_save_checkpoint(const fpk_sim* sim, const char* path);

#ifdef __cplusplus
}
#endif
#endif
