/* fillerpack C ABI (C99). Every call returns an fpk_status; on failure
 * fpk_last_error() gives a thread-local message naming the bad argument.
 * No C++ exception, abort or exit ever crosses this boundary. */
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
#define FPK_VERSION_MINOR 1
#define FPK_VERSION_PATCH 0
#define FPK_ABI_VERSION 0

/* Status codes: pinned values, never reused; more may be added later. */
typedef enum fpk_status {
  FPK_OK = 0,
  FPK_ERR_NULL = 1,          /* a required pointer argument is NULL */
  FPK_ERR_INVALID = 2,       /* an argument is out of range, NaN or inconsistent */
  FPK_ERR_IO = 3,            /* a file could not be read or written */
  FPK_ERR_NUMERIC = 4,       /* the run stopped: fixed-point overflow, non-finite value */
  FPK_ERR_BUFFER_SIZE = 5,   /* a caller buffer is too small; the needed size is reported */
  FPK_ERR_INTERNAL = 99
} fpk_status;

typedef struct fpk_sim fpk_sim; /* opaque */

FPK_API const char* fpk_version(void);
FPK_API int32_t fpk_abi_version(void);
FPK_API const char* fpk_last_error(void);

/* Creates a simulation from a scene file (see docs/scene-format.md). */
FPK_API fpk_status fpk_sim_from_scene(const char* path, fpk_sim** out);
/* Restores a simulation from a checkpoint; threads <= 0 keeps the saved count. */
FPK_API fpk_status fpk_sim_from_checkpoint(const char* path, int32_t threads, fpk_sim** out);
/* Destroying NULL is a harmless no-op. */
FPK_API void fpk_sim_destroy(fpk_sim* sim);

FPK_API fpk_status fpk_sim_run(fpk_sim* sim, int64_t steps);
FPK_API fpk_status fpk_sim_save_checkpoint(const fpk_sim* sim, const char* path);
FPK_API fpk_status fpk_sim_step(const fpk_sim* sim, int64_t* step);
FPK_API fpk_status fpk_sim_packing_fraction(const fpk_sim* sim, double* xi);
FPK_API fpk_status fpk_sim_state_hash(const fpk_sim* sim, uint64_t* hash);

#ifdef __cplusplus
}
#endif
#endif
