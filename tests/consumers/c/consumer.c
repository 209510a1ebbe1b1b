/* Out-of-tree C consumer of an installed annsph: the same P, T, K as eos-query on the reference
 * states (to 1e-12 relative, flags equal), the same FILE:LINE message for a malformed file,
 * and error codes, not crashes, for bad handles and inputs.
 * usage: consumer_c EOS REFERENCE.csv MALFORMED.ANNp EXPECTED_ERROR.txt */
#include <annsph/eos.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int failures = 0;
#define EXPECT(cond, ...)                          \
  do {                                             \
    if (!(cond)) {                                 \
      fprintf(stderr, "FAIL %s:%d: ", __FILE__, __LINE__); \
      fprintf(stderr, __VA_ARGS__);                \
      fputc('\n', stderr);                         \
      ++failures;                                  \
    }                                              \
  } while (0)

static int close_rel(double a, double b) { return fabs(a - b) <= 1e-12 * fmax(fabs(b), 1e-300); }

int main(int argc, char** argv) {
  if (argc != 5) {
    fprintf(stderr, "usage: consumer_c EOS REFERENCE.csv MALFORMED.ANNp EXPECTED_ERROR.txt\n");
    return 2;
  }
  enum { N = 1000 };
  static double rho[N], E[N], Pr[N], Tr[N], Kr[N], P[N], T[N], K[N];
  static int flag_ref[N];
  static unsigned char flag[N];
  FILE* f = fopen(argv[2], "r");
  char line[512];
  if (!f || !fgets(line, sizeof line, f)) return fprintf(stderr, "cannot read %s\n", argv[2]), 2;
  int n = 0;
  while (n < N && fscanf(f, "%lf,%lf,%lf,%lf,%lf,%d", &rho[n], &E[n], &Pr[n], &Tr[n], &Kr[n], &flag_ref[n]) == 6) ++n;
  fclose(f);
  EXPECT(n == N, "read %d reference states, expected %d", n, N);

  annsph_eos_t eos = 0;
  int st = annsph_eos_open(argv[1], ANNSPH_EOS_POLICY_CLAMP, &eos);
  EXPECT(st == ANNSPH_EOS_OK, "open: %s", annsph_eos_last_error());
  size_t outside = 0;
  st = annsph_eos_evaluate_batch(eos, (size_t)n, rho, E, P, T, K, flag, &outside);
  EXPECT(st == ANNSPH_EOS_OK, "batch: %s", annsph_eos_last_error());
  int bad = 0, out_ref = 0;
  for (int i = 0; i < n; ++i) {
    out_ref += !flag_ref[i];
    if (!close_rel(P[i], Pr[i]) || !close_rel(T[i], Tr[i]) || !close_rel(K[i], Kr[i]) || flag[i] != flag_ref[i]) ++bad;
  }
  EXPECT(bad == 0, "%d of %d states differ from eos-query", bad, n);
  EXPECT(out_ref > 0 && (size_t)out_ref == outside, "outside: %zu, eos-query %d", outside, out_ref);
  /* the scalar call agrees too */
  for (int i = 0; i < n; i += 97) {
    annsph_eos_state s;
    st = annsph_eos_evaluate(eos, rho[i], E[i], &s, NULL);
    EXPECT(st == ANNSPH_EOS_OK && close_rel(s.P, Pr[i]) && close_rel(s.T, Tr[i]) && close_rel(s.K, Kr[i]) &&
               s.in_range == flag_ref[i], "scalar state %d", i);
  }

  /* malformed file: the message eos-query prints */
  char expected[1024] = "";
  f = fopen(argv[4], "r");
  if (!f || !fgets(expected, sizeof expected, f)) return fprintf(stderr, "cannot read %s\n", argv[4]), 2;
  fclose(f);
  expected[strcspn(expected, "\n")] = 0;
  annsph_eos_t broken = 0;
  st = annsph_eos_open(argv[3], ANNSPH_EOS_POLICY_ERROR, &broken);
  EXPECT(st == ANNSPH_EOS_ERR_FILE && broken == 0, "malformed file opened (status %d)", st);
  EXPECT(strcmp(annsph_eos_last_error(), expected) == 0, "message '%s', expected '%s'", annsph_eos_last_error(), expected);

  /* bad handles and inputs give codes */
  annsph_eos_state s;
  EXPECT(annsph_eos_evaluate(0, 9000, 1e5, &s, NULL) == ANNSPH_EOS_ERR_HANDLE, "null handle");
  EXPECT(annsph_eos_evaluate(eos, NAN, 1e5, &s, NULL) == ANNSPH_EOS_ERR_ARGUMENT, "NaN rho");
  double nan_E[2] = {1e5, NAN};
  EXPECT(annsph_eos_evaluate_batch(eos, 2, rho, nan_E, P, T, K, NULL, NULL) == ANNSPH_EOS_ERR_ARGUMENT, "NaN in batch");
  EXPECT(annsph_eos_evaluate_batch(eos, 2, rho, NULL, P, T, K, NULL, NULL) == ANNSPH_EOS_ERR_ARGUMENT, "null array");
  EXPECT(annsph_eos_open(argv[1], 7, &broken) == ANNSPH_EOS_ERR_ARGUMENT, "bad policy");
  EXPECT(annsph_eos_close(eos) == ANNSPH_EOS_OK, "close");
  EXPECT(annsph_eos_evaluate(eos, 9000, 1e5, &s, NULL) == ANNSPH_EOS_ERR_HANDLE, "closed handle");
  EXPECT(annsph_eos_close(eos) == ANNSPH_EOS_ERR_HANDLE, "double close");

  if (failures) return 1;
  printf("consumer_c: %d states agree with eos-query (%d outside the box), bad input handled\n", n, out_ref);
  return 0;
}
