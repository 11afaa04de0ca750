/* A C99 host: runs the quick example through the C ABI and checks misuse gets a status and a message. */
#include <stdio.h>
#include <string.h>

#include "fillerpack.h"

#define CHECK(cond)                                              \
  do {                                                           \
    if (!(cond)) {                                               \
      fprintf(stderr, "FAILED %s:%d: %s (last error: %s)\n", __FILE__, __LINE__, #cond, fpk_last_error()); \
      return 1;                                                  \
    }                                                            \
  } while (0)

int main(int argc, char** argv) {
  fpk_sim* sim = NULL;
  int64_t step = -1;
  double xi = 0.0;
  CHECK(argc == 2);
  CHECK(fpk_sim_from_scene(NULL, &sim) == FPK_ERR_NULL && strstr(fpk_last_error(), "path") != NULL);
  CHECK(fpk_sim_from_scene("/nonexistent.scene", &sim) == FPK_ERR_IO && sim == NULL);
  CHECK(fpk_sim_run(NULL, 10) == FPK_ERR_NULL);
  fpk_sim_destroy(NULL);
  CHECK(fpk_sim_from_scene(argv[1], &sim) == FPK_OK && sim != NULL);
  CHECK(fpk_sim_run(sim, -1) == FPK_ERR_INVALID && strstr(fpk_last_error(), "steps") != NULL);
  CHECK(fpk_sim_run(sim, 100) == FPK_OK);
  CHECK(fpk_sim_step(sim, &step) == FPK_OK && step == 100);
  CHECK(fpk_sim_packing_fraction(sim, &xi) == FPK_OK && xi > 0.0 && xi < 1.0);
  printf("C host: step %lld, xi = %.4f\n", (long long)step, xi);
  fpk_sim_destroy(sim);
  return 0;
}
