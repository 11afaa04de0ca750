/* The shape library through the C ABI: fpk_sim_add_shape_template for every shape, its argument checks, and
 * fpk_sim_template_volumes against the analytic offset-hull values (docs/shapes.md). */
#include <math.h>
#include <string.h>

#include "check.h"

#define EXPECT_FAIL(call, status, word)                                                                 \
  do {                                                                                                  \
    const fpk_status got_ = (call);                                                                     \
    if (got_ != (status) || strstr(fpk_last_error(), (word)) == NULL) {                                 \
      fprintf(stderr, "FAILED %s:%d: %s gave %d (want %d), message '%s' (want '%s')\n", __FILE__, __LINE__, \
              #call, (int)got_, (int)(status), fpk_last_error(), (word));                               \
      exit(1);                                                                                          \
    }                                                                                                   \
  } while (0)

static int close_to(double a, double b, double rel) { return fabs(a - b) <= rel * fabs(b); }

int main(void) {
  const double d = 1.0555465648134660; /* Gamma(11/12): BH diameter for sigma = epsilon = kT = 1, n = 12 */
  const double pi = 3.14159265358979323846;
  fpk_sim* sim = NULL;
  int32_t type = -1, t[7], k;
  int64_t counts[7] = {1, 1, 1, 1, 1, 1, 1};
  double hull = 0, uni = 0, e;
  CHECK(fpk_sim_create(&sim) == FPK_OK);
  CHECK(fpk_sim_add_sphere_type(sim, "s", 1, 1, 1, &type) == FPK_OK);

  EXPECT_FAIL(fpk_sim_add_shape_template(NULL, "rod", type, 3, 0, t), FPK_ERR_NULL, "'sim'");
  EXPECT_FAIL(fpk_sim_add_shape_template(sim, NULL, type, 3, 0, t), FPK_ERR_NULL, "'shape'");
  EXPECT_FAIL(fpk_sim_add_shape_template(sim, "sphere", type, 3, 0, t), FPK_ERR_INVALID, "'shape'");
  EXPECT_FAIL(fpk_sim_add_shape_template(sim, "rod", 5, 3, 0, t), FPK_ERR_INVALID, "'type'");
  EXPECT_FAIL(fpk_sim_add_shape_template(sim, "rod", type, 1, 0, t), FPK_ERR_INVALID, "'k' must be in 2..1000");
  EXPECT_FAIL(fpk_sim_add_shape_template(sim, "platelet_hex", type, 0, 0, t), FPK_ERR_INVALID, "'k' must be in 1..100");
  EXPECT_FAIL(fpk_sim_add_shape_template(sim, "tetrahedron", type, 3, NAN, t), FPK_ERR_INVALID, "'spacing'");
  EXPECT_FAIL(fpk_sim_add_shape_template(sim, "octahedron", type, 3, -1.0, t), FPK_ERR_INVALID, "'spacing'");

  CHECK(fpk_sim_add_shape_template(sim, "rod", type, 5, 0, &t[0]) == FPK_OK && strcmp(fpk_last_error(), "") == 0);
  CHECK(fpk_sim_add_shape_template(sim, "platelet_square", type, 3, 1.0, &t[1]) == FPK_OK);
  CHECK(fpk_sim_add_shape_template(sim, "platelet_hex", type, 2, 0, &t[2]) == FPK_OK);
  CHECK(fpk_sim_add_shape_template(sim, "tetrahedron", type, 3, 0, &t[3]) == FPK_OK);
  CHECK(fpk_sim_add_shape_template(sim, "octahedron", type, 3, 0, &t[4]) == FPK_OK);
  CHECK(fpk_sim_add_cube_template(sim, type, 3, 1, 0, &t[5]) == FPK_OK);
  CHECK(fpk_sim_add_sphere_template(sim, type, &t[6]) == FPK_OK);
  for (k = 0; k < 7; ++k) CHECK(t[k] == k);
  EXPECT_FAIL(fpk_sim_template_volumes(sim, 0, &hull, &uni), FPK_ERR_STATE, "start");
  CHECK(fpk_sim_place_on_lattice(sim, counts, 7, 0, 0) == FPK_OK);
  CHECK(fpk_sim_start(sim) == FPK_OK);
  EXPECT_FAIL(fpk_sim_add_shape_template(sim, "rod", type, 3, 0, t), FPK_ERR_STATE, "");

  EXPECT_FAIL(fpk_sim_template_volumes(sim, 7, &hull, &uni), FPK_ERR_INVALID, "'templ'");
  EXPECT_FAIL(fpk_sim_template_volumes(sim, -1, &hull, &uni), FPK_ERR_INVALID, "'templ'");
  EXPECT_FAIL(fpk_sim_template_volumes(sim, 0, NULL, &uni), FPK_ERR_NULL, "'hull'");
  EXPECT_FAIL(fpk_sim_template_volumes(sim, 0, &hull, NULL), FPK_ERR_NULL, "'union_volume'");
  EXPECT_FAIL(fpk_sim_template_volumes(NULL, 0, &hull, &uni), FPK_ERR_NULL, "'sim'");

  /* rod of 5 at a = 1: hull d^2 (4 + d); union 5 spheres less 4 lenses at distance 1 */
  CHECK(fpk_sim_template_volumes(sim, t[0], &hull, &uni) == FPK_OK && strcmp(fpk_last_error(), "") == 0);
  CHECK(close_to(hull, d * d * (4 + d), 1e-12));
  {
    const double r = d / 2, cap = 2 * r - 1;
    const double lens = pi * cap * cap * (1 + 4 * r) / 12;
    CHECK(close_to(uni, 5 * 4.0 / 3 * pi * r * r * r - 4 * lens, 1e-9));
  }
  CHECK(fpk_sim_template_volumes(sim, t[1], &hull, &uni) == FPK_OK);
  CHECK(close_to(hull, d * (2 + d) * (2 + d), 1e-12) && uni < hull);
  CHECK(fpk_sim_template_volumes(sim, t[3], &hull, &uni) == FPK_OK);
  e = 2 + sqrt(6.0) * d;
  CHECK(close_to(hull, e * e * e / (6 * sqrt(2.0)), 1e-12) && uni < hull);
  CHECK(fpk_sim_template_volumes(sim, t[4], &hull, &uni) == FPK_OK);
  e = 2 + sqrt(6.0) / 2 * d;
  CHECK(close_to(hull, sqrt(2.0) / 3 * e * e * e, 1e-12) && uni < hull);
  CHECK(fpk_sim_template_volumes(sim, t[5], &hull, &uni) == FPK_OK);
  CHECK(close_to(hull, (2 + d) * (2 + d) * (2 + d), 1e-12) && uni < hull);
  CHECK(fpk_sim_template_volumes(sim, t[6], &hull, &uni) == FPK_OK);
  CHECK(close_to(hull, pi * d * d * d / 6, 1e-14) && close_to(uni, hull, 1e-12));

  CHECK(fpk_sim_run(sim, 5) == FPK_OK);
  EXPECT_FAIL(fpk_sim_set_volume_convention(sim, FPK_VOLUME_UNION), FPK_ERR_STATE, "frozen");
  fpk_sim_destroy(sim);

  /* The union convention: 8 paper cubes in a box of side 20 pack the union volume, 8 x 15.8898... / 8000, and
   * p* = beta p <s> uses it as the size volume; the hull convention gives (2 + d)^3 per cube. */
  {
    const double centres[24] = {2.5, 2.5, 2.5, 12.5, 2.5, 2.5, 2.5, 12.5, 2.5, 2.5, 2.5, 12.5,
                                12.5, 12.5, 2.5, 12.5, 2.5, 12.5, 2.5, 12.5, 12.5, 12.5, 12.5, 12.5};
    int conv;
    for (conv = 0; conv < 2; ++conv) {
      double xi = 0, vol_h = 0, vol_u = 0;
      CHECK(fpk_sim_create(&sim) == FPK_OK);
      EXPECT_FAIL(fpk_sim_set_volume_convention(sim, 2), FPK_ERR_INVALID, "'convention'");
      EXPECT_FAIL(fpk_sim_set_volume_convention(sim, -1), FPK_ERR_INVALID, "FPK_VOLUME_UNION (1)");
      EXPECT_FAIL(fpk_sim_set_volume_convention(NULL, FPK_VOLUME_HULL), FPK_ERR_NULL, "'sim'");
      CHECK(fpk_sim_set_volume_convention(sim, conv ? FPK_VOLUME_UNION : FPK_VOLUME_HULL) == FPK_OK &&
            strcmp(fpk_last_error(), "") == 0);
      CHECK(fpk_sim_add_sphere_type(sim, "s", 1, 1, 1, &type) == FPK_OK);
      CHECK(fpk_sim_add_cube_template(sim, type, 3, 1, 0, &k) == FPK_OK);
      CHECK(fpk_sim_add_bodies(sim, k, 8, centres, NULL) == FPK_OK);
      CHECK(fpk_sim_set_box(sim, 20.0) == FPK_OK);
      CHECK(fpk_sim_start(sim) == FPK_OK);
      CHECK(fpk_sim_packing_fraction(sim, &xi) == FPK_OK);
      CHECK(fpk_sim_template_volumes(sim, k, &vol_h, &vol_u) == FPK_OK);
      CHECK(close_to(xi, 8 * (conv ? vol_u : vol_h) / 8000.0, 1e-12));
      CHECK(conv ? close_to(vol_u, 15.8898479324, 1e-9) : close_to(vol_h, (2 + d) * (2 + d) * (2 + d), 1e-12));
      fpk_sim_destroy(sim);
    }
  }
  printf("shapes: ok\n");
  return 0;
}
