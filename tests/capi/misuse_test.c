/* Misuses the C ABI on purpose: every call must return the right status and a message that names the
 * problem, and nothing may crash (this test also runs under ASan/UBSan). Usage: fpk_capi_misuse SCENE */
#include <math.h>
#include <string.h>

#include "check.h"

/* The call returned `status` and the last error mentions `word`. */
#define EXPECT_FAIL(call, status, word)                                                            \
  do {                                                                                             \
    const fpk_status got_ = (call);                                                                \
    if (got_ != (status) || strstr(fpk_last_error(), (word)) == NULL) {                            \
      fprintf(stderr, "FAILED %s:%d: %s gave status %d (want %d), message '%s' (want '%s')\n", __FILE__, \
              __LINE__, #call, (int)got_, (int)(status), fpk_last_error(), (word));                \
      exit(1);                                                                                     \
    }                                                                                              \
  } while (0)

static int32_t cancel_at_30(int64_t step, void* user) {
  (void)user;
  return step >= 30;
}

static void null_handles_and_pointers(void) {
  fpk_sim* sim = NULL;
  double x = 0.0;
  uint64_t h = 0;
  EXPECT_FAIL(fpk_sim_create(NULL), FPK_ERR_NULL, "'out'");
  EXPECT_FAIL(fpk_sim_from_scene(NULL, &sim), FPK_ERR_NULL, "'path'");
  EXPECT_FAIL(fpk_sim_from_checkpoint("x", 1, NULL), FPK_ERR_NULL, "'out'");
  EXPECT_FAIL(fpk_sim_run(NULL, 10), FPK_ERR_NULL, "'sim'");
  EXPECT_FAIL(fpk_sim_set_kappa(NULL, 1.0), FPK_ERR_NULL, "'sim'");
  EXPECT_FAIL(fpk_sim_packing_fraction(NULL, &x), FPK_ERR_NULL, "'sim'");
  EXPECT_FAIL(fpk_sim_state_hash(NULL, &h), FPK_ERR_NULL, "'sim'");
  EXPECT_FAIL(fpk_sim_get_centres(NULL, &x, 3), FPK_ERR_NULL, "'sim'");
  fpk_sim_destroy(NULL);
  CHECK(fpk_sim_create(&sim) == FPK_OK);
  EXPECT_FAIL(fpk_sim_add_sphere_type(sim, NULL, 1, 1, 1, NULL), FPK_ERR_NULL, "'name'");
  EXPECT_FAIL(fpk_sim_add_template(sim, 2, NULL, NULL, 0.0, NULL), FPK_ERR_NULL, "'positions'");
  fpk_sim_destroy(sim);
}

static void bad_values(void) {
  fpk_sim* sim = NULL;
  int32_t t = -1;
  const double pos[6] = {0, 0, 0, 1, 0, 0};
  const int32_t types[2] = {0, 5};
  const double centre[3] = {1, 1, 1}, not_unit[4] = {2, 0, 0, 0};
  CHECK(fpk_sim_create(&sim) == FPK_OK);
  EXPECT_FAIL(fpk_sim_set_kappa(sim, NAN), FPK_ERR_INVALID, "'kappa'");
  EXPECT_FAIL(fpk_sim_set_kappa(sim, -1.0), FPK_ERR_INVALID, "'kappa'");
  EXPECT_FAIL(fpk_sim_set_temperature(sim, 0.0), FPK_ERR_INVALID, "'kT'");
  EXPECT_FAIL(fpk_sim_set_timestep(sim, INFINITY), FPK_ERR_INVALID, "'dt'");
  EXPECT_FAIL(fpk_sim_set_pressure_star(sim, NAN), FPK_ERR_INVALID, "'p_star'");
  EXPECT_FAIL(fpk_sim_set_beta_pressure(sim, -2.0), FPK_ERR_INVALID, "'beta_p'");
  EXPECT_FAIL(fpk_sim_set_exponent(sim, 3), FPK_ERR_INVALID, "'n'");
  EXPECT_FAIL(fpk_sim_set_threads(sim, 0), FPK_ERR_INVALID, "'threads'");
  EXPECT_FAIL(fpk_sim_set_cutoff(sim, 7, 0.0), FPK_ERR_INVALID, "'mode'");
  EXPECT_FAIL(fpk_sim_set_cutoff(sim, FPK_CUTOFF_PER_PAIR, 2.0), FPK_ERR_INVALID, "'r_cut'");
  EXPECT_FAIL(fpk_sim_set_integrator(sim, 9), FPK_ERR_INVALID, "'integrator'");
  EXPECT_FAIL(fpk_sim_set_volume_convention(sim, 2), FPK_ERR_INVALID, "'convention'");
  EXPECT_FAIL(fpk_sim_set_volume_convention(NULL, FPK_VOLUME_UNION), FPK_ERR_NULL, "'sim'");
  EXPECT_FAIL(fpk_sim_set_compression(sim, 3, 0), FPK_ERR_INVALID, "'mode'");
  EXPECT_FAIL(fpk_sim_set_compression(sim, FPK_COMPRESSION_RAMP, -1), FPK_ERR_INVALID, "'steps'");
  EXPECT_FAIL(fpk_sim_set_compression(sim, FPK_COMPRESSION_OFF, 500), FPK_ERR_INVALID, "'steps'");
  CHECK(fpk_sim_set_compression(sim, FPK_COMPRESSION_RAMP, 500) == FPK_OK);
  CHECK(fpk_sim_set_compression(sim, FPK_COMPRESSION_AUTO, 0) == FPK_OK);
  EXPECT_FAIL(fpk_sim_set_box(sim, -1.0), FPK_ERR_INVALID, "'side'");
  EXPECT_FAIL(fpk_sim_add_sphere_type(sim, "a", 1.0, NAN, 1.0, &t), FPK_ERR_INVALID, "'epsilon'");
  EXPECT_FAIL(fpk_sim_add_sphere_template(sim, 0, &t), FPK_ERR_INVALID, "'type'");
  CHECK(fpk_sim_add_sphere_type(sim, "a", 1.0, 1.0, 1.0, &t) == FPK_OK && t == 0);
  CHECK(strcmp(fpk_last_error(), "") == 0);
  EXPECT_FAIL(fpk_sim_set_seed(NULL, 1), FPK_ERR_NULL, "'sim'");
  CHECK(fpk_sim_set_seed(sim, 1) == FPK_OK && strcmp(fpk_last_error(), "") == 0);
  EXPECT_FAIL(fpk_sim_add_cube_template(sim, 0, 1, 1, 0.0, &t), FPK_ERR_INVALID, "'per_edge'");
  EXPECT_FAIL(fpk_sim_add_template(sim, 2, pos, types, 0.0, &t), FPK_ERR_INVALID, "unknown type 5");
  EXPECT_FAIL(fpk_sim_add_bodies(sim, 0, 1, centre, NULL), FPK_ERR_INVALID, "'templ'");
  CHECK(fpk_sim_add_sphere_template(sim, 0, &t) == FPK_OK && t == 0);
  EXPECT_FAIL(fpk_sim_add_bodies(sim, 0, 1, centre, not_unit), FPK_ERR_INVALID, "unit quaternion");
  EXPECT_FAIL(fpk_sim_add_bodies(sim, 0, 0, centre, NULL), FPK_ERR_INVALID, "'count'");
  /* Bodies without a box: the start says what is missing. */
  CHECK(fpk_sim_add_bodies(sim, 0, 1, centre, NULL) == FPK_OK);
  EXPECT_FAIL(fpk_sim_start(sim), FPK_ERR_INVALID, "no box");
  fpk_sim_destroy(sim);
}

static void out_of_order(const char* scene) {
  fpk_sim* sim = NULL;
  double x = 0.0;
  int32_t t = 0;
  int64_t n = 0, counts[1] = {27}, done = -1;
  CHECK(fpk_sim_create(&sim) == FPK_OK);
  EXPECT_FAIL(fpk_sim_packing_fraction(sim, &x), FPK_ERR_STATE, "not started");
  EXPECT_FAIL(fpk_sim_counts(sim, &n, &n), FPK_ERR_STATE, "not started");
  EXPECT_FAIL(fpk_sim_save_checkpoint(sim, "never.ckpt"), FPK_ERR_STATE, "not started");
  EXPECT_FAIL(fpk_sim_start(sim), FPK_ERR_INVALID, "no sphere types");
  CHECK(fpk_sim_add_sphere_type(sim, "a", 1.0, 1.0, 1.0, &t) == FPK_OK);
  EXPECT_FAIL(fpk_sim_run(sim, 1), FPK_ERR_INVALID, "no body templates");
  CHECK(fpk_sim_add_sphere_template(sim, 0, &t) == FPK_OK);
  EXPECT_FAIL(fpk_sim_place_on_lattice(sim, counts, 2, 0.0, 0), FPK_ERR_INVALID, "'n_templates'");
  CHECK(fpk_sim_place_on_lattice(sim, counts, 1, 0.0, 0) == FPK_OK);
  EXPECT_FAIL(fpk_sim_add_bodies(sim, 0, 1, &x, NULL), FPK_ERR_STATE, "one or the other");
  CHECK(fpk_sim_run(sim, 5) == FPK_OK);
  EXPECT_FAIL(fpk_sim_set_kappa(sim, 1.0), FPK_ERR_STATE, "frozen");
  EXPECT_FAIL(fpk_sim_set_volume_convention(sim, FPK_VOLUME_UNION), FPK_ERR_STATE, "frozen");
  EXPECT_FAIL(fpk_sim_add_sphere_type(sim, "b", 1.0, 1.0, 1.0, &t), FPK_ERR_STATE, "frozen");
  EXPECT_FAIL(fpk_sim_start(sim), FPK_ERR_STATE, "frozen");
  CHECK(fpk_sim_set_threads(sim, 2) == FPK_OK); /* allowed at any time */
  EXPECT_FAIL(fpk_sim_run_with_progress(sim, 10, 0, NULL, NULL, &done), FPK_ERR_INVALID, "'every'");
  fpk_sim_destroy(sim);
  /* A scene-loaded simulation is started: setup is refused, the run can be cancelled. */
  CHECK(fpk_sim_from_scene(scene, &sim) == FPK_OK);
  EXPECT_FAIL(fpk_sim_set_seed(sim, 3), FPK_ERR_STATE, "frozen");
  EXPECT_FAIL(fpk_sim_run_with_progress(sim, 100, 10, cancel_at_30, NULL, &done), FPK_CANCELLED, "after 30 of 100");
  CHECK(done == 30);
  CHECK(fpk_sim_run(sim, 1) == FPK_OK && strcmp(fpk_last_error(), "") == 0);
  fpk_sim_destroy(sim);
}

static void buffers(const char* scene) {
  fpk_sim* sim = NULL;
  double small[3], wxyz[4 * 16];
  int32_t templ[4];
  CHECK(fpk_sim_from_scene(scene, &sim) == FPK_OK);
  EXPECT_FAIL(fpk_sim_get_centres(sim, small, 3), FPK_ERR_BUFFER_SIZE, "needs 48");
  EXPECT_FAIL(fpk_sim_get_centres(sim, NULL, 48), FPK_ERR_NULL, "'buffer'");
  EXPECT_FAIL(fpk_sim_get_centres(sim, small, -1), FPK_ERR_BUFFER_SIZE, "'len' is -1");
  EXPECT_FAIL(fpk_sim_get_orientations(sim, wxyz, 4 * 16 - 1), FPK_ERR_BUFFER_SIZE, "needs 64");
  EXPECT_FAIL(fpk_sim_get_sphere_positions(sim, wxyz, 64), FPK_ERR_BUFFER_SIZE, "needs 648");
  EXPECT_FAIL(fpk_sim_get_body_templates(sim, templ, 4), FPK_ERR_BUFFER_SIZE, "needs 16");
  CHECK(fpk_sim_get_orientations(sim, wxyz, 64) == FPK_OK && strcmp(fpk_last_error(), "") == 0);
  /* Every successful call clears the message, getters and setters alike. */
  EXPECT_FAIL(fpk_sim_get_centres(sim, small, 3), FPK_ERR_BUFFER_SIZE, "needs 48");
  {
    int64_t step = -1;
    CHECK(fpk_sim_step(sim, &step) == FPK_OK && strcmp(fpk_last_error(), "") == 0);
  }
  fpk_sim_destroy(sim);
}

static void bad_checkpoints(const char* scene) {
  const char* dir = getenv("FPK_TEST_TMPDIR");
  char good[1024], cut[1024];
  fpk_sim* sim = NULL;
  fpk_sim* back = NULL;
  FILE *in, *out;
  long size, k;
  CHECK(dir != NULL);
  snprintf(good, sizeof good, "%s/misuse_good.ckpt", dir);
  snprintf(cut, sizeof cut, "%s/misuse_truncated.ckpt", dir);
  CHECK(fpk_sim_from_scene(scene, &sim) == FPK_OK && fpk_sim_run(sim, 10) == FPK_OK);
  CHECK(fpk_sim_save_checkpoint(sim, good) == FPK_OK);
  EXPECT_FAIL(fpk_sim_save_checkpoint(sim, "/nonexistent-dir/x.ckpt"), FPK_ERR_IO, "nonexistent-dir");
  fpk_sim_destroy(sim);
  /* Copy all but the last 100 bytes. */
  in = fopen(good, "rb");
  CHECK(in != NULL && fseek(in, 0, SEEK_END) == 0);
  size = ftell(in);
  rewind(in);
  out = fopen(cut, "wb");
  CHECK(out != NULL && size > 100);
  for (k = 0; k < size - 100; ++k) fputc(fgetc(in), out);
  fclose(in);
  fclose(out);
  EXPECT_FAIL(fpk_sim_from_checkpoint(cut, 0, &back), FPK_ERR_IO, "misuse_truncated.ckpt");
  CHECK(back == NULL);
  EXPECT_FAIL(fpk_sim_from_checkpoint(scene, 0, &back), FPK_ERR_IO, "hosts.scene");
  EXPECT_FAIL(fpk_sim_from_checkpoint("/nonexistent.ckpt", 0, &back), FPK_ERR_IO, "nonexistent.ckpt");
  EXPECT_FAIL(fpk_sim_from_checkpoint(good, 5000, &back), FPK_ERR_INVALID, "'threads'");
  CHECK(fpk_sim_from_checkpoint(good, 0, &back) == FPK_OK);
  fpk_sim_destroy(back);
}

int main(int argc, char** argv) {
  CHECK(argc == 2);
  null_handles_and_pointers();
  bad_values();
  out_of_order(argv[1]);
  buffers(argv[1]);
  bad_checkpoints(argv[1]);
  printf("C ABI misuse: every call gave the right status and a message\n");
  return 0;
}
