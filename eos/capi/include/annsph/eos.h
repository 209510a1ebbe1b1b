/* annsph/eos.h: C interface of the annsph ANN equation of state (rho, E) -> (P, T, K).
 *
 * SI units throughout: rho kg/m^3, E J/kg (from the static 0 K zero-pressure crystal), P Pa,
 * T K, K (bulk modulus) Pa; derivatives in the matching units (Pa m^3/kg, Pa kg/J, ...).
 *
 * Every function returns an annsph_eos_status; on anything but ANNSPH_EOS_OK the outputs are
 * unspecified and annsph_eos_last_error() describes what went wrong (for a malformed file the
 * same "FILE:LINE: expected ..." text eos-query prints). No C++ exception crosses this
 * interface. A handle may be used by many threads at once; closing it while other threads
 * still evaluate through it waits for them. Handles are never reused: a closed or invented
 * handle gives ANNSPH_EOS_ERR_HANDLE, never a crash.
 *
 * Outside the training box the net extrapolates badly; the policy given at open time decides:
 * ERROR refuses the call, WARN evaluates as given, CLAMP evaluates at the nearest box state.
 * WARN and CLAMP report the state as not in range. NaN or infinite inputs are always refused. */
#ifndef ANNSPH_EOS_H
#define ANNSPH_EOS_H

#include <stddef.h>
#include <stdint.h>

#if defined(_WIN32)
#define ANNSPH_EOS_API
#else
#define ANNSPH_EOS_API __attribute__((visibility("default")))
#endif

#ifdef __cplusplus
extern "C" {
#endif

#define ANNSPH_EOS_VERSION_MAJOR 0
#define ANNSPH_EOS_VERSION_MINOR 1
#define ANNSPH_EOS_VERSION_PATCH 0

typedef int64_t annsph_eos_t; /* 0 is never a valid handle */

typedef enum {
  ANNSPH_EOS_OK = 0,
  ANNSPH_EOS_ERR_HANDLE = 1,          /* null, closed or unknown handle */
  ANNSPH_EOS_ERR_ARGUMENT = 2,        /* null pointer, NaN input, bad policy, length mismatch */
  ANNSPH_EOS_ERR_FILE = 3,            /* missing, unreadable or malformed EOS file */
  ANNSPH_EOS_ERR_OUT_OF_RANGE = 4,    /* outside the training box under the ERROR policy */
  ANNSPH_EOS_ERR_NO_SOLUTION = 5,     /* inverse query without a solution in the box */
  ANNSPH_EOS_ERR_INTERNAL = 6         /* a bug or out of memory */
} annsph_eos_status;

typedef enum {
  ANNSPH_EOS_POLICY_ERROR = 0,
  ANNSPH_EOS_POLICY_WARN = 1,
  ANNSPH_EOS_POLICY_CLAMP = 2
} annsph_eos_policy;

typedef struct {
  double P, T, K; /* Pa, K, Pa */
  int in_range;   /* 1 inside the training box, 0 outside */
} annsph_eos_state;

typedef struct {
  double dP_drho, dP_dE; /* Pa m^3/kg, Pa kg/J */
  double dT_drho, dT_dE; /* K m^3/kg, K kg/J */
  double dK_drho, dK_dE; /* Pa m^3/kg, Pa kg/J */
} annsph_eos_derivatives;

/* "0.1.0": the library's version (may differ from the header's when linked dynamically). */
ANNSPH_EOS_API const char* annsph_eos_version(void);
/* Short fixed name of a status ("ANNSPH_EOS_ERR_FILE"). */
ANNSPH_EOS_API const char* annsph_eos_status_name(int status);
/* The message of this thread's last failed call; "" if none. Valid until this thread's next call. */
ANNSPH_EOS_API const char* annsph_eos_last_error(void);

/* Records MSG as this thread's last error and returns STATUS: for language bindings that
 * check their own arguments (array sizes) and report through annsph_eos_last_error(). */
ANNSPH_EOS_API int annsph_eos_set_last_error(int status, const char* msg);

/* Reads PATH (Cu.EOS.ANNp format) and PATH.json when present (training box). */
ANNSPH_EOS_API int annsph_eos_open(const char* path, int policy, annsph_eos_t* handle);
ANNSPH_EOS_API int annsph_eos_close(annsph_eos_t handle);
ANNSPH_EOS_API int annsph_eos_policy_of(annsph_eos_t handle, int* policy);
/* Training box: rho in [rho_min, rho_max] kg/m^3, E in [E_min, E_max] J/kg. */
ANNSPH_EOS_API int annsph_eos_box(annsph_eos_t handle, double* rho_min, double* rho_max, double* E_min,
                                  double* E_max);

/* One state; d may be NULL. */
ANNSPH_EOS_API int annsph_eos_evaluate(annsph_eos_t handle, double rho, double E, annsph_eos_state* state,
                                       annsph_eos_derivatives* d);

/* N states, structure of arrays. in_range (1/0 per state) and n_outside may be NULL. */
ANNSPH_EOS_API int annsph_eos_evaluate_batch(annsph_eos_t handle, size_t n, const double* rho, const double* E,
                                             double* P, double* T, double* K, unsigned char* in_range,
                                             size_t* n_outside);
/* As annsph_eos_evaluate_batch, plus the six derivatives (all required). */
ANNSPH_EOS_API int annsph_eos_evaluate_batch_derivatives(annsph_eos_t handle, size_t n, const double* rho,
                                                         const double* E, double* P, double* T, double* K,
                                                         unsigned char* in_range, double* dP_drho,
                                                         double* dP_dE, double* dT_drho, double* dT_dE,
                                                         double* dK_drho, double* dK_dE);

/* 1 when (rho, E) lies in the training box; the policy plays no part. */
ANNSPH_EOS_API int annsph_eos_in_range(annsph_eos_t handle, double rho, double E, int* inside);
ANNSPH_EOS_API int annsph_eos_in_range_batch(annsph_eos_t handle, size_t n, const double* rho,
                                             const double* E, unsigned char* inside);

/* Inverse queries, searched inside the training box. E at (rho, T); (rho, E) at (P, T).
 * state (may be NULL) receives the state at the solution. */
ANNSPH_EOS_API int annsph_eos_E_from_rho_T(annsph_eos_t handle, double rho, double T, double* E,
                                           annsph_eos_state* state);
ANNSPH_EOS_API int annsph_eos_rho_E_from_P_T(annsph_eos_t handle, double P, double T, double* rho, double* E,
                                             annsph_eos_state* state);
/* Batched inverses: a state without a solution gets NaN outputs and solved = 0 (the call still
 * succeeds); solved and n_failed may be NULL. */
ANNSPH_EOS_API int annsph_eos_E_from_rho_T_batch(annsph_eos_t handle, size_t n, const double* rho,
                                                 const double* T, double* E, double* P, double* K,
                                                 unsigned char* solved, size_t* n_failed);
ANNSPH_EOS_API int annsph_eos_rho_E_from_P_T_batch(annsph_eos_t handle, size_t n, const double* P,
                                                   const double* T, double* rho, double* E, double* K,
                                                   unsigned char* solved, size_t* n_failed);

#ifdef __cplusplus
}
#endif

#endif /* ANNSPH_EOS_H */
