/* Every exception type of lib/math/error.h reaches a C host as the status that header names:
 *   IoError -> FPK_ERR_IO, Error -> FPK_ERR_INVALID, OverflowError and GuardError -> FPK_ERR_NUMERIC,
 * each with a message that names what went wrong.
 * usage: fpk_capi_error_map BAD_KEY_SCENE */
#include <stdio.h>
#include <string.h>

#include "check.h"

static void expect(fpk_status got, fpk_status want, const char* needle, const char* what) {
  if (got != want || !strstr(fpk_last_error(), needle)) {
    fprintf(stderr, "FAILED %s: status %d (want %d), message '%s' (want it to contain '%s')\n", what, (int)got,
            (int)want, fpk_last_error(), needle);
    exit(1);
  }
  printf("%s: status %d, '%s'\n", what, (int)got, fpk_last_error());
}

/* 27 free spheres on a lattice at temperature kT and time step dt, started. */
static fpk_sim* spheres(double kT, double dt) {
  fpk_sim* s = NULL;
  int32_t type = -1, templ = -1;
  const int64_t counts[1] = {27};
  CHECK(fpk_sim_create(&s) == FPK_OK);
  CHECK(fpk_sim_add_sphere_type(s, "a", 1.0, 1.0, 1.0, &type) == FPK_OK);
  CHECK(fpk_sim_add_sphere_template(s, type, &templ) == FPK_OK);
  CHECK(fpk_sim_place_on_lattice(s, counts, 1, 0.0, 0) == FPK_OK);
  CHECK(fpk_sim_set_temperature(s, kT) == FPK_OK);
  CHECK(fpk_sim_set_timestep(s, dt) == FPK_OK);
  CHECK(fpk_sim_start(s) == FPK_OK);
  return s;
}

int main(int argc, char** argv) {
  fpk_sim* s = NULL;
  int64_t step = -1;
  CHECK(argc == 2);

  expect(fpk_sim_from_scene("/nonexistent-dir/x.scene", &s), FPK_ERR_IO, "nonexistent-dir", "IoError");
  CHECK(s == NULL);
  expect(fpk_sim_from_scene(argv[1], &s), FPK_ERR_INVALID, "kapa", "Error");
  CHECK(s == NULL);

  /* dt = 0.5, a hundred times the default: spheres run into each other and a pair force outgrows the
   * fixed-point range within a few steps. */
  s = spheres(1.0, 0.5);
  expect(fpk_sim_run(s, 50), FPK_ERR_NUMERIC, "fixed-point overflow", "OverflowError");
  CHECK(strncmp(fpk_last_error(), "fpk_sim_run: ", 13) == 0); /* the function called, not the one it calls */
  CHECK(fpk_sim_step(s, &step) == FPK_OK && step >= 0 && step < 50);
  fpk_sim_destroy(s);

  /* kT = 1e300: the momenta drawn at start are about 1e150, and the first step leaves the positions non-finite,
   * which the state guard reports. */
  s = spheres(1e300, 0.005);
  expect(fpk_sim_run(s, 50), FPK_ERR_NUMERIC, "not finite", "GuardError (non-finite state)");
  CHECK(fpk_sim_step(s, &step) == FPK_OK && step >= 0 && step < 50);
  fpk_sim_destroy(s);

  printf("OK: every exception type maps to its documented status\n");
  return 0;
}
