/* Randomised misuse of the C ABI: a fixed-seed pseudo-random sequence of calls, in random order, on random
 * handles (live, NULL, or destroyed and then created again: a freed pointer is never passed, that would be
 * the caller's undefined behaviour), with random argument values (NaN, infinities, negative, zero, huge,
 * ordinary) and random buffer lengths. After every call:
 *   - the status is one of the fpk_status values of fillerpack.h,
 *   - fpk_last_error() is never NULL; it is "" after FPK_OK and a non-empty message after any other status,
 *   - a creating call that fails leaves *out NULL, one that succeeds gives a handle,
 *   - a getter never writes past the length it was given (canaries after the buffer).
 * Nothing may crash; this test also runs under ASan/UBSan (FPK_SANITIZE=ON). Sizes are chosen so that
 * every valid call stays small (a few bodies, a few steps), and values that are valid but huge (step
 * counts) only go with a progress callback that cancels, so the whole run takes about a second.
 *
 * Usage: fpk_capi_random_misuse SCENE [SEED [CALLS]]; FPK_TEST_TMPDIR names a scratch folder. SCENE is one
 * of the scenes the file calls pick from (tests/data/hosts.scene); the test writes a smaller one itself. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

#define N_SLOTS 4
#define BUF_CAP 4096 /* elements of the getters' buffers, canaries included */
#define N_PATHS 8

static uint64_t rng_state;

/* xorshift64*: small, deterministic on every platform. */
static uint64_t next_u64(void) {
  rng_state ^= rng_state >> 12;
  rng_state ^= rng_state << 25;
  rng_state ^= rng_state >> 27;
  return rng_state * 0x2545F4914F6CDD1DULL;
}
static int below(int n) { return (int)(next_u64() % (uint64_t)n); }

static double any_double(void) {
  static const double pool[] = {0.0, -0.0, 1.0, 0.5, 2.0, 3.0, 0.005, 1e-300, 5e-324, 1e300, -1.0, -1e300,
                                1.7976931348623157e308, 12.0, 0.3, 4.5};
  switch (below(8)) {
    case 0: return NAN;
    case 1: return INFINITY;
    case 2: return -INFINITY;
    case 3: return (double)(next_u64() >> 11) / 9007199254740992.0 * 20.0 - 5.0; /* [-5, 15) */
    default: return pool[below((int)(sizeof pool / sizeof pool[0]))];
  }
}
/* A positive, ordinary value most of the time (so setups get far enough to start), anything otherwise. */
static double mostly_sane(double sane) { return below(3) == 0 ? any_double() : sane; }

static int32_t any_i32(void) {
  static const int32_t pool[] = {0, 1, 2, 3, -1, 5, 7, 12, 100, 101, 400, 401, 1024, 1025, INT32_MAX, INT32_MIN};
  return pool[below((int)(sizeof pool / sizeof pool[0]))];
}
/* Thread counts: a few valid ones (a valid 1024 would start 1024 threads, slowly), and invalid ones. */
static int32_t any_threads(void) {
  static const int32_t pool[] = {1, 2, 3, 0, -1, 1025, INT32_MAX, INT32_MIN};
  return pool[below(8)];
}
/* Counts: never a valid count large enough to make a call slow. */
static int64_t any_count(void) {
  static const int64_t pool[] = {0, 1, 2, 3, 4, 8, -1, -3, 100000001, INT64_MAX, INT64_MIN, 1000001};
  return pool[below((int)(sizeof pool / sizeof pool[0]))];
}
/* A buffer length in elements: within the buffer's room (passing more than the room would be the
 * caller's own overflow), negative, or zero. */
static int64_t any_len(int64_t room) {
  switch (below(6)) {
    case 0: return -1;
    case 1: return INT64_MIN;
    case 2: return 0;
    case 3: return room;
    default: return (int64_t)(next_u64() % (uint64_t)(room + 1));
  }
}

static int32_t cancel_now(int64_t step, void* user) {
  (void)step;
  (void)user;
  return 1;
}
static int32_t cancel_after_two(int64_t step, void* user) {
  (void)user;
  return step >= 2;
}

static fpk_sim* slots[N_SLOTS];
static char paths[N_PATHS][1024];
static long n_calls, n_ok, by_status[100];
static const char* last_call = "";

static void fail_at(const char* what, fpk_status s) {
  fprintf(stderr, "FAILED after call %ld (%s): %s; status %d, message '%s'\n", n_calls, last_call, what, (int)s,
          fpk_last_error() ? fpk_last_error() : "(NULL)");
  exit(1);
}

/* The checks every call gets. */
static void check_status(fpk_status s) {
  const char* msg = fpk_last_error();
  ++n_calls;
  switch (s) {
    case FPK_OK: case FPK_ERR_NULL: case FPK_ERR_INVALID: case FPK_ERR_IO: case FPK_ERR_NUMERIC:
    case FPK_ERR_BUFFER_SIZE: case FPK_ERR_STATE: case FPK_CANCELLED: case FPK_ERR_INTERNAL: break;
    default: fail_at("status is not an fpk_status value", s);
  }
  ++by_status[(int)s];
  if (msg == NULL) fail_at("fpk_last_error() is NULL", s);
  if (s == FPK_OK && msg[0] != '\0') fail_at("FPK_OK with a non-empty fpk_last_error()", s);
  if (s != FPK_OK && msg[0] == '\0') fail_at("a failure with an empty fpk_last_error()", s);
  if (s == FPK_OK) ++n_ok;
}

#define CALL(expr) (last_call = #expr, check_status(expr))

/* NULL one time in eight, otherwise a live handle if there is one. */
static fpk_sim* any_handle(void) {
  int k, start = below(N_SLOTS);
  if (below(8) == 0) return NULL;
  for (k = 0; k < N_SLOTS; ++k)
    if (slots[(start + k) % N_SLOTS]) return slots[(start + k) % N_SLOTS];
  return NULL;
}

/* Creating calls: fill a slot (its old handle destroyed first), check the out-pointer contract. */
static void create_into(int k) {
  fpk_sim* made = NULL;
  fpk_status s;
  fpk_sim_destroy(slots[k]);
  slots[k] = NULL;
  switch (below(4)) {
    case 0: s = fpk_sim_create(&made); last_call = "fpk_sim_create"; break;
    case 1: s = fpk_sim_from_scene(paths[below(2) ? 7 : below(N_PATHS)], &made); last_call = "fpk_sim_from_scene"; break;
    case 2: s = fpk_sim_from_checkpoint(paths[below(N_PATHS)], any_threads(), &made);
      last_call = "fpk_sim_from_checkpoint"; break;
    default: /* the NULL out-pointer */
      s = below(2) ? fpk_sim_create(NULL) : fpk_sim_from_scene(paths[below(N_PATHS)], NULL);
      last_call = "create with out = NULL";
      check_status(s);
      if (s != FPK_ERR_NULL) fail_at("a NULL out-pointer is not FPK_ERR_NULL", s);
      return;
  }
  check_status(s);
  if (s == FPK_OK && made == NULL) fail_at("FPK_OK but no handle", s);
  if (s != FPK_OK && made != NULL) fail_at("a failed creation returned a handle", s);
  slots[k] = made;
}

static double dbuf[BUF_CAP];
static int32_t ibuf[BUF_CAP];
#define CANARY_D 1234567.25
#define CANARY_I 0x5a5a5a5a

/* A getter of `len` elements: everything from len on must still hold the canary. */
static void check_canaries(int64_t len, int is_int) {
  int64_t from = len < 0 ? 0 : len, i;
  for (i = from; i < BUF_CAP; ++i)
    if (is_int ? ibuf[i] != CANARY_I : dbuf[i] != CANARY_D) fail_at("a getter wrote past the given length", FPK_OK);
}

static void getter(void) {
  const fpk_sim* sim = any_handle();
  const int64_t room = BUF_CAP - 16; /* canaries stay after the largest length */
  const int64_t len = any_len(room);
  const int null_buf = below(8) == 0;
  int i, which = below(6);
  for (i = 0; i < BUF_CAP; ++i) dbuf[i] = CANARY_D, ibuf[i] = CANARY_I;
  switch (which) {
    case 0: CALL(fpk_sim_get_centres(sim, null_buf ? NULL : dbuf, len)); break;
    case 1: CALL(fpk_sim_get_orientations(sim, null_buf ? NULL : dbuf, len)); break;
    case 2: CALL(fpk_sim_get_momenta(sim, null_buf ? NULL : dbuf, len)); break;
    case 3: CALL(fpk_sim_get_angular_momenta(sim, null_buf ? NULL : dbuf, len)); break;
    case 4: CALL(fpk_sim_get_sphere_positions(sim, null_buf ? NULL : dbuf, len)); break;
    default: CALL(fpk_sim_get_body_templates(sim, null_buf ? NULL : ibuf, len)); break;
  }
  check_canaries(len, which == 5);
}

static void observable(void) {
  const fpk_sim* sim = any_handle();
  double a = 0.0, b = 0.0;
  int64_t n = 0, m = 0;
  uint64_t h = 0;
  const int null_out = below(6) == 0;
  switch (below(8)) {
    case 0: CALL(fpk_sim_step(sim, null_out ? NULL : &n)); break;
    case 1: CALL(fpk_sim_volume(sim, null_out ? NULL : &a)); break;
    case 2: CALL(fpk_sim_packing_fraction(sim, null_out ? NULL : &a)); break;
    case 3: CALL(fpk_sim_pressure_star(sim, null_out ? NULL : &a)); break;
    case 4: CALL(fpk_sim_beta_pressure(sim, null_out ? NULL : &a)); break;
    case 5: CALL(fpk_sim_temperature(sim, null_out ? NULL : &a, below(2) ? NULL : &b)); break;
    case 6: CALL(fpk_sim_state_hash(sim, null_out ? NULL : &h)); break;
    default: CALL(fpk_sim_counts(sim, below(3) ? &n : NULL, below(3) ? &m : NULL)); break;
  }
}

static void setup_call(void) {
  fpk_sim* sim = any_handle();
  int32_t out = -7;
  int32_t* outp = below(6) == 0 ? NULL : &out;
  switch (below(21)) {
    case 0: {
      static const char* names[] = {"a", "b", "", "with space", "s"};
      CALL(fpk_sim_add_sphere_type(sim, below(8) == 0 ? NULL : names[below(5)], mostly_sane(1.0), mostly_sane(1.0),
                                   mostly_sane(1.0), outp));
      break;
    }
    case 1: CALL(fpk_sim_add_sphere_template(sim, below(3) ? below(3) : any_i32(), outp)); break;
    case 2: {
      static const int32_t edges[] = {2, 3, 3, 1, 0, -1, 101, INT32_MAX};
      CALL(fpk_sim_add_cube_template(sim, below(3) ? below(2) : any_i32(), edges[below(8)], below(2),
                                     below(2) ? 0.0 : any_double(), outp));
      break;
    }
    case 3: {
      double pos[12];
      int32_t types[4];
      int64_t n = below(4) ? 1 + below(4) : any_count();
      int k;
      for (k = 0; k < 12; ++k) pos[k] = below(10) ? (double)below(5) - 2.0 : any_double();
      for (k = 0; k < 4; ++k) types[k] = below(6) ? below(2) : any_i32();
      /* n may exceed the arrays' 4 spheres only when it is invalid anyway (negative or > 10^6), never
       * with a count the library would read. */
      if (n > 4 && n <= 1000000) n = 4;
      CALL(fpk_sim_add_template(sim, n, below(8) ? pos : NULL, below(8) ? types : NULL,
                                below(2) ? 0.0 : any_double(), outp));
      break;
    }
    case 4: {
      double centres[3 * 8], quats[4 * 8];
      int64_t count = below(3) ? 1 + below(8) : any_count();
      int k;
      if (count > 8 && count <= 100000000) count = 8;
      for (k = 0; k < 3 * 8; ++k) centres[k] = below(12) ? (double)below(60) / 10.0 : any_double();
      for (k = 0; k < 8; ++k) {
        quats[4 * k] = 1.0, quats[4 * k + 1] = quats[4 * k + 2] = quats[4 * k + 3] = 0.0;
        if (below(6) == 0) quats[4 * k + below(4)] = any_double();
      }
      CALL(fpk_sim_add_bodies(sim, below(3) ? below(2) : any_i32(), count, below(10) ? centres : NULL,
                              below(2) ? NULL : quats));
      break;
    }
    case 5: {
      int64_t counts[4];
      int64_t n = below(3) ? 1 + below(2) : any_count();
      int k;
      for (k = 0; k < 4; ++k) counts[k] = below(4) ? below(5) : any_count();
      if (n > 4 && n <= 100000000) n = 4;
      CALL(fpk_sim_place_on_lattice(sim, below(10) ? counts : NULL, n, below(2) ? 0.0 : any_double(), below(2)));
      break;
    }
    case 6: CALL(fpk_sim_set_box(sim, mostly_sane(8.0))); break;
    case 7: CALL(fpk_sim_set_exponent(sim, below(2) ? 12 : any_i32())); break;
    case 8: CALL(fpk_sim_set_temperature(sim, mostly_sane(1.0))); break;
    case 9: CALL(fpk_sim_set_kappa(sim, mostly_sane(4.5))); break;
    case 10: CALL(fpk_sim_set_pressure_star(sim, mostly_sane(2.0))); break;
    case 11: CALL(fpk_sim_set_beta_pressure(sim, mostly_sane(0.1))); break;
    case 12: CALL(fpk_sim_set_constant_volume(sim)); break;
    case 13: CALL(fpk_sim_set_timestep(sim, mostly_sane(0.005))); break;
    case 14: CALL(fpk_sim_set_tau_p(sim, mostly_sane(5.0))); break;
    case 15: CALL(fpk_sim_set_seed(sim, below(2) ? next_u64() : (uint64_t)below(3))); break;
    case 16: CALL(fpk_sim_set_cutoff(sim, below(3) ? below(2) : any_i32(), below(2) ? 0.0 : any_double())); break;
    case 17: CALL(fpk_sim_set_integrator(sim, below(3) ? below(2) : any_i32())); break;
    case 18: CALL(fpk_sim_set_volume_convention(sim, below(3) ? below(2) : any_i32())); break;
    case 19: CALL(fpk_sim_set_compression(sim, below(3) ? below(3) : any_i32(), below(3) ? below(3) * 1000 : any_count()));
      break;
    default: CALL(fpk_sim_set_skin(sim, mostly_sane(0.3))); break;
  }
  if (outp && out != -7 && out < 0) fail_at("an index output is negative", FPK_OK);
}

static void run_call(void) {
  fpk_sim* sim = any_handle();
  int64_t done = -5;
  static const int64_t small[] = {0, 1, 2, 3, -1, INT64_MIN};
  static const int64_t every[] = {1, 2, 0, -1, INT64_MIN, INT64_MAX};
  switch (below(6)) {
    case 0: CALL(fpk_sim_start(sim)); break;
    case 1: CALL(fpk_sim_run(sim, small[below(6)])); break;
    case 2: {
      fpk_status s;
      const int64_t steps = small[below(6)];
      s = fpk_sim_run_with_progress(sim, steps, every[below(6)], below(2) ? cancel_after_two : NULL, NULL,
                                    below(4) ? &done : NULL);
      last_call = "fpk_sim_run_with_progress";
      check_status(s);
      if (done != -5 && (done < 0 || (steps >= 0 && done > steps))) fail_at("*done is out of range", s);
      break;
    }
    case 3: /* a valid but endless step count: only with a callback that cancels at the first call */
      CALL(fpk_sim_run_with_progress(sim, INT64_MAX, 1, cancel_now, NULL, &done));
      break;
    case 4: {
      CALL(fpk_sim_set_threads(sim, any_threads()));
      break;
    }
    default: CALL(fpk_sim_save_checkpoint(sim, below(10) ? paths[below(N_PATHS)] : NULL)); break;
  }
}

int main(int argc, char** argv) {
  const char* dir = getenv("FPK_TEST_TMPDIR");
  const unsigned long long seed = argc > 2 ? strtoull(argv[2], NULL, 10) : 20260417ULL;
  const long calls = argc > 3 ? strtol(argv[3], NULL, 10) : 20000;
  FILE* f;
  int k;
  CHECK(argc >= 2 && dir != NULL);
  rng_state = seed * 0x9E3779B97F4A7C15ULL + 1; /* never 0 */
  /* Paths the file calls pick from: the scene, checkpoints this test writes, a garbage file, a folder, a
   * missing folder, the empty string and a tiny scene (scenes are also tried as checkpoints and the other
   * way round). */
  /* The scene is copied first: paths are also saved to, and the source tree must never be written. */
  snprintf(paths[0], sizeof paths[0], "%s/random_misuse_copy.scene", dir);
  {
    FILE* in = fopen(argv[1], "rb");
    FILE* out = fopen(paths[0], "wb");
    int c;
    CHECK(in != NULL && out != NULL);
    while ((c = fgetc(in)) != EOF) fputc(c, out);
    fclose(in);
    fclose(out);
  }
  snprintf(paths[1], sizeof paths[1], "%s/random_misuse_a.ckpt", dir);
  snprintf(paths[2], sizeof paths[2], "%s/random_misuse_b.ckpt", dir);
  snprintf(paths[3], sizeof paths[3], "%s/random_misuse_garbage.ckpt", dir);
  snprintf(paths[4], sizeof paths[4], "%s", dir);
  snprintf(paths[5], sizeof paths[5], "%s/no-such-dir/x.ckpt", dir);
  paths[6][0] = '\0';
  snprintf(paths[7], sizeof paths[7], "%s/random_misuse_tiny.scene", dir);
  remove(paths[1]);
  remove(paths[2]);
  f = fopen(paths[3], "wb");
  CHECK(f != NULL);
  fputs("FPKCKPT1 this is not a checkpoint", f);
  fclose(f);
  /* A scene of three bodies: loading it is cheap, so it can be loaded often. */
  f = fopen(paths[7], "w");
  CHECK(f != NULL);
  fputs("sphere_type = s 1 1 1\nbody = sphere s 2\nbody = cube 2 filled s 1\nensemble = nvt\nbox = 6\nseed = 3\n", f);
  fclose(f);

  CHECK(fpk_version() != NULL && fpk_abi_version() == FPK_ABI_VERSION);
  while (n_calls < calls) {
    switch (below(40)) {
      case 0: case 1: case 2: case 3: create_into(below(N_SLOTS)); break;
      case 4: /* destroy; the slot then holds NULL until something is created in it again */
        k = below(N_SLOTS);
        fpk_sim_destroy(slots[k]);
        slots[k] = NULL;
        break;
      case 5: case 6: case 7: case 8: case 9: case 10: getter(); break;
      case 11: case 12: case 13: case 14: case 15: case 16: observable(); break;
      case 17: case 18: case 19: case 20: case 21: case 22: case 23: case 24: case 25: case 26: case 27: case 28:
      case 29: case 30: case 31: case 32: setup_call(); break;
      default: run_call(); break;
    }
  }
  for (k = 0; k < N_SLOTS; ++k) fpk_sim_destroy(slots[k]);
  printf("random C ABI misuse (seed %llu): %ld calls, %ld OK; by status:", seed, n_calls, n_ok);
  for (k = 0; k < 100; ++k)
    if (by_status[k]) printf(" %d:%ld", k, by_status[k]);
  printf("\n");
  return 0;
}
