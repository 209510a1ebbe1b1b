/* eos-capi-bench: evaluations per second through the C interface (annsph_eos_evaluate_batch and
 * the scalar annsph_eos_evaluate) on the states eos-bench --eos uses. Single thread, best of 3.
 * usage: eos-capi-bench --eos FILE [--n N] */
#include <annsph/eos.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(int argc, char** argv) {
  const char* path = NULL;
  long n = 1000000;
  for (int i = 1; i < argc; ++i) {
    if (!strcmp(argv[i], "--eos") && i + 1 < argc) path = argv[++i];
    else if (!strcmp(argv[i], "--n") && i + 1 < argc) n = atol(argv[++i]);
    else path = NULL, i = argc;
  }
  if (!path || n < 1) {
    fprintf(stderr, "usage: eos-capi-bench --eos FILE [--n N]\n");
    return 2;
  }
  annsph_eos_t eos;
  if (annsph_eos_open(path, ANNSPH_EOS_POLICY_WARN, &eos) != ANNSPH_EOS_OK) {
    fprintf(stderr, "eos-capi-bench: %s\n", annsph_eos_last_error());
    return 2;
  }
  double r0, r1, e0, e1;
  annsph_eos_box(eos, &r0, &r1, &e0, &e1);
  double* buf = malloc(sizeof(double) * 5 * (size_t)n);
  double *rho = buf, *E = buf + n, *P = buf + 2 * n, *T = buf + 3 * n, *K = buf + 4 * n;
  for (long i = 0; i < n; ++i) {
    rho[i] = r0 + (r1 - r0) * (double)((i * 7919) % n) / (double)n;
    E[i] = e0 + (e1 - e0) * (double)((i * 104729) % n) / (double)n;
  }
  double best_batch = 0, best_scalar = 0, sink = 0;
  for (int rep = 0; rep < 4; ++rep) { /* the first is a warm-up */
    double t0 = now();
    if (annsph_eos_evaluate_batch(eos, (size_t)n, rho, E, P, T, K, NULL, NULL) != ANNSPH_EOS_OK) return 1;
    double rate = n / (now() - t0);
    if (rep && rate > best_batch) best_batch = rate;
    t0 = now();
    for (long i = 0; i < n; ++i) {
      annsph_eos_state s;
      annsph_eos_evaluate(eos, rho[i], E[i], &s, NULL);
      sink += s.P;
    }
    rate = n / (now() - t0);
    if (rep && rate > best_scalar) best_scalar = rate;
  }
  printf("eos-capi-bench: %s, %ld states, 1 thread, best of 3 (evaluations/s)\n"
         "  C batch  annsph_eos_evaluate_batch   %8.2f M/s\n"
         "  C scalar annsph_eos_evaluate         %8.2f M/s\n",
         path, n, best_batch / 1e6, best_scalar / 1e6);
  annsph_eos_close(eos);
  free(buf);
  return sink == 12345.678 ? 3 : 0;
}
