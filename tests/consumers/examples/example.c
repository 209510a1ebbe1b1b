#include <annsph/eos.h>
#include <stdio.h>

int main(int argc, char** argv) {
  annsph_eos_t eos;
  if (annsph_eos_open(argc > 1 ? argv[1] : "Cu.EOS.ANNp", ANNSPH_EOS_POLICY_CLAMP, &eos) != ANNSPH_EOS_OK) {
    fprintf(stderr, "%s\n", annsph_eos_last_error());
    return 1;
  }
  double rho[3] = {8000, 8900, 9800}, E[3] = {1e5, 2e5, 3e5}; /* kg/m^3, J/kg */
  double P[3], T[3], K[3];                                  /* Pa, K, Pa */
  unsigned char inside[3];
  if (annsph_eos_evaluate_batch(eos, 3, rho, E, P, T, K, inside, NULL) != ANNSPH_EOS_OK) {
    fprintf(stderr, "%s\n", annsph_eos_last_error());
    return 1;
  }
  for (int i = 0; i < 3; ++i) printf("rho %g E %g -> P %g Pa, T %g K, K %g Pa\n", rho[i], E[i], P[i], T[i], K[i]);
  double E300;
  if (annsph_eos_E_from_rho_T(eos, 8900, 300, &E300, NULL) == ANNSPH_EOS_OK) printf("E(8900, 300 K) = %g J/kg\n", E300);
  annsph_eos_close(eos);
  return 0;
}
