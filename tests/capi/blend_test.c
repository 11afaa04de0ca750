/* Blends through the C ABI: every size-distribution form samples through fpk_sim_add_component and
 * fpk_sim_set_blend, the glass-bead blend built by setup calls runs to the same state hash as the same blend read
 * from tests/data/blend.scene, and misuse (bad forms, lengths, amounts, order) is an error with a message.
 * Usage: fpk_capi_blend SCENE_FILE */
#include <math.h>
#include <string.h>

#include "check.h"

/* A one-type sphere blend of one component, sampled into `bodies` bodies. */
static fpk_sim* blend_of(int32_t form, const double* psd, int64_t len, int64_t bodies) {
  fpk_sim* sim = NULL;
  int32_t type, templ, component;
  CHECK(fpk_sim_create(&sim) == FPK_OK);
  CHECK(fpk_sim_add_sphere_type(sim, "glass", 1.0, 1.0, 1.0, &type) == FPK_OK);
  CHECK(fpk_sim_add_sphere_template(sim, type, &templ) == FPK_OK);
  CHECK(fpk_sim_add_component(sim, "beads", templ, form, psd, len, 1.0, 0.0, 0.0, &component) == FPK_OK);
  CHECK(component == 0);
  CHECK(fpk_sim_set_blend(sim, bodies, 0, 0.005, 0.005, 0, 0.1) == FPK_OK);
  CHECK(fpk_sim_set_cutoff(sim, FPK_CUTOFF_PER_PAIR, 0.0) == FPK_OK);
  CHECK(fpk_sim_set_timestep(sim, 0.002) == FPK_OK);
  CHECK(fpk_sim_set_pressure_star(sim, 1.0) == FPK_OK);
  CHECK(fpk_sim_set_seed(sim, 11) == FPK_OK);
  return sim;
}

/* The sample's classes hold every body, their given volume shares sum to 1, and the sample is close to the
 * distribution (its distance counts a fine tail raised beyond the 0.5 % asked, so the bodies must hold the
 * coarsest class: 1500 for the log-normal, 2000 for every form). */
static void check_sample(fpk_sim* sim, int64_t bodies) {
  int64_t classes = 0, k, total = 0, nb = 0, ns = 0;
  double given = 0.0, fine, coarse, ks, share;
  CHECK(fpk_sim_component_class_count(sim, 0, &classes) == FPK_OK && classes >= 3);
  for (k = 0; k < classes; ++k) {
    double d, asked, g;
    int64_t n;
    int32_t templ;
    CHECK(fpk_sim_component_class(sim, 0, k, &d, &n, &asked, &g, &templ) == FPK_OK);
    CHECK(d > 0.0 && asked >= 0.0 && g >= 0.0 && (n == 0) == (templ < 0));
    total += n;
    given += g;
  }
  CHECK(total == bodies);
  CHECK(fabs(given - 1.0) < 1e-12);
  CHECK(fpk_sim_component_sample(sim, 0, &fine, &coarse, &ks, &share) == FPK_OK);
  CHECK(fine >= 0.005 - 1e-15 && coarse >= 0.0 && ks < 0.06 && fabs(share - 1.0) < 1e-12);
  CHECK(fpk_sim_counts(sim, &nb, &ns) == FPK_OK && nb == bodies);
}

static void every_form_samples(void) {
  const double log_normal[2] = {1.0, 1.35}, rosin_rammler[2] = {1.0, 3.0}, power_law[3] = {0.5, 2.0, 1.5};
  const double quantiles[3] = {0.7, 1.0, 1.45};
  const double table[7] = {0.5, 0.8, 1.2, 2.0, 20.0, 50.0, 30.0}; /* 4 edges, 3 percents */
  const struct {
    int32_t form;
    const double* psd;
    int64_t len;
  } cases[6] = {{FPK_PSD_LOG_NORMAL, log_normal, 2},         {FPK_PSD_ROSIN_RAMMLER, rosin_rammler, 2},
                {FPK_PSD_POWER_LAW, power_law, 3},           {FPK_PSD_QUANTILES_LOG_NORMAL, quantiles, 3},
                {FPK_PSD_QUANTILES_ROSIN_RAMMLER, quantiles, 3}, {FPK_PSD_TABLE, table, 7}};
  int c;
  for (c = 0; c < 6; ++c) {
    fpk_sim* sim = blend_of(cases[c].form, cases[c].psd, cases[c].len, 2000);
    CHECK(fpk_sim_start(sim) == FPK_OK);
    check_sample(sim, 2000);
    fpk_sim_destroy(sim);
  }
  printf("C host: every size-distribution form sampled into 2000 bodies\n");
}

static void same_bits_as_the_scene(const char* scene) {
  const double log_normal[2] = {1.0, 1.35};
  uint64_t built = 0, loaded = 0;
  fpk_sim* sim = blend_of(FPK_PSD_LOG_NORMAL, log_normal, 2, 1500);
  fpk_sim* from_file = NULL;
  CHECK(fpk_sim_run(sim, 40) == FPK_OK);
  check_sample(sim, 1500);
  CHECK(fpk_sim_state_hash(sim, &built) == FPK_OK);
  CHECK(fpk_sim_from_scene(scene, &from_file) == FPK_OK);
  {
    int32_t components = 0;
    CHECK(fpk_sim_component_count(from_file, &components) == FPK_OK && components == 1);
    CHECK(fpk_sim_component_count(sim, &components) == FPK_OK && components == 1);
  }
  check_sample(from_file, 1500);
  CHECK(fpk_sim_run(from_file, 40) == FPK_OK);
  CHECK(fpk_sim_state_hash(from_file, &loaded) == FPK_OK);
  CHECK(built == loaded);
  fpk_sim_destroy(sim);
  fpk_sim_destroy(from_file);
  /* (the scene's blend times its skin, skin = auto; the setup calls keep 0.3: the skin changes no bit) */
  printf("C host: the blend built by setup calls and the scene give the same state after 40 steps\n");
}

static void expect(fpk_status got, fpk_status want, const char* words) {
  CHECK(got == want);
  CHECK(strstr(fpk_last_error(), words) != NULL);
}

static void misuse_is_named(void) {
  const double log_normal[2] = {1.0, 1.35}, bad_gsd[2] = {1.0, 0.5}, nan_psd[2] = {1.0, NAN};
  const double three[3] = {1.0, 1.35, 2.0}; /* one value too many for a log-normal */
  const double short_table[7] = {0.5, 0.8, 1.2, 2.0, 20.0, 50.0, 20.0}; /* sums to 90 */
  const double bad_quantiles[3] = {1.0, 0.7, 1.45};
  fpk_sim* sim = NULL;
  int32_t type, templ, component;
  int64_t classes;
  const int64_t counts[1] = {10};
  CHECK(fpk_sim_create(&sim) == FPK_OK);
  CHECK(fpk_sim_add_sphere_type(sim, "glass", 1.0, 1.0, 1.0, &type) == FPK_OK);
  CHECK(fpk_sim_add_sphere_template(sim, type, &templ) == FPK_OK);
  CHECK(fpk_sim_set_skin(sim, FPK_SKIN_AUTO) == FPK_OK); /* the timed skin; any other negative one is refused */
  expect(fpk_sim_set_skin(sim, -2.0), FPK_ERR_INVALID, "skin");
  expect(fpk_sim_add_component(sim, "x", 1, FPK_PSD_LOG_NORMAL, log_normal, 2, 1.0, 0.0, 0.0, &component),
         FPK_ERR_INVALID, "argument 'templ' is 1");
  expect(fpk_sim_add_component(sim, "x", templ, 9, log_normal, 2, 1.0, 0.0, 0.0, &component), FPK_ERR_INVALID,
         "argument 'psd_form' is 9");
  expect(fpk_sim_add_component(sim, "x", templ, FPK_PSD_LOG_NORMAL, three, 3, 1.0, 0.0, 0.0, &component),
         FPK_ERR_INVALID, "takes 2 values");
  expect(fpk_sim_add_component(sim, "x", templ, FPK_PSD_LOG_NORMAL, bad_gsd, 2, 1.0, 0.0, 0.0, &component),
         FPK_ERR_INVALID, "geometric standard deviation");
  expect(fpk_sim_add_component(sim, "x", templ, FPK_PSD_LOG_NORMAL, nan_psd, 2, 1.0, 0.0, 0.0, &component),
         FPK_ERR_INVALID, "non-finite value at 1");
  expect(fpk_sim_add_component(sim, "x", templ, FPK_PSD_TABLE, short_table, 7, 1.0, 0.0, 0.0, &component),
         FPK_ERR_INVALID, "sum to 90");
  expect(fpk_sim_add_component(sim, "x", templ, FPK_PSD_TABLE, short_table, 6, 1.0, 0.0, 0.0, &component),
         FPK_ERR_INVALID, "2n + 1 values");
  expect(fpk_sim_add_component(sim, "x", templ, FPK_PSD_QUANTILES_LOG_NORMAL, bad_quantiles, 3, 1.0, 0.0, 0.0,
                               &component), FPK_ERR_INVALID, "d10 < d50 < d90");
  expect(fpk_sim_add_component(sim, "x", templ, FPK_PSD_LOG_NORMAL, log_normal, 2, 0.0, 0.0, 0.0, &component),
         FPK_ERR_INVALID, "give the amount");
  expect(fpk_sim_add_component(sim, "x", templ, FPK_PSD_LOG_NORMAL, log_normal, 2, 0.0, 0.5, 0.0, &component),
         FPK_ERR_INVALID, "argument 'density'");
  expect(fpk_sim_add_component(NULL, "x", templ, FPK_PSD_LOG_NORMAL, log_normal, 2, 1.0, 0.0, 0.0, &component),
         FPK_ERR_NULL, "sim");
  expect(fpk_sim_add_component(sim, "x", templ, FPK_PSD_LOG_NORMAL, NULL, 2, 1.0, 0.0, 0.0, &component), FPK_ERR_NULL,
         "psd");
  expect(fpk_sim_set_blend(sim, 0, 0, 0.005, 0.005, 0, 0.0), FPK_ERR_INVALID, "argument 'bodies' is 0");
  expect(fpk_sim_set_blend(sim, 100, 0, 0.5, 0.005, 0, 0.0), FPK_ERR_INVALID, "tails must be in 0..0.2");
  expect(fpk_sim_component_class_count(sim, 0, &classes), FPK_ERR_STATE, "has not started");
  /* A blend without components, and components without a blend, say so at start. */
  CHECK(fpk_sim_set_blend(sim, 100, 0, 0.005, 0.005, 0, 0.0) == FPK_OK);
  expect(fpk_sim_place_on_lattice(sim, counts, 1, 0.0, 0), FPK_ERR_STATE, "a blend is its own start");
  expect(fpk_sim_start(sim), FPK_ERR_INVALID, "no component was added");
  fpk_sim_destroy(sim);
  /* Too few bodies for the coarse particles of a 10:1 power law at constant pressure. */
  {
    const double wide[3] = {1.0, 10.0, 3.0};
    sim = blend_of(FPK_PSD_POWER_LAW, wide, 3, 4);
    expect(fpk_sim_start(sim), FPK_ERR_INVALID, "cannot hold its coarsest particles");
    fpk_sim_destroy(sim);
  }
  sim = blend_of(FPK_PSD_LOG_NORMAL, log_normal, 2, 1000);
  CHECK(fpk_sim_start(sim) == FPK_OK);
  expect(fpk_sim_component_class_count(sim, 1, &classes), FPK_ERR_INVALID, "argument 'component' is 1");
  expect(fpk_sim_component_class(sim, 0, 1000, NULL, NULL, NULL, NULL, NULL), FPK_ERR_INVALID, "argument 'cls' is 1000");
  expect(fpk_sim_component_class_count(sim, 0, NULL), FPK_ERR_NULL, "classes");
  expect(fpk_sim_add_component(sim, "x", templ, FPK_PSD_LOG_NORMAL, log_normal, 2, 1.0, 0.0, 0.0, &component),
         FPK_ERR_STATE, "setup is frozen");
  fpk_sim_destroy(sim);
  printf("C host: blend misuse is named\n");
}

int main(int argc, char** argv) {
  CHECK(argc == 2);
  every_form_samples();
  same_bits_as_the_scene(argv[1]);
  misuse_is_named();
  return 0;
}
