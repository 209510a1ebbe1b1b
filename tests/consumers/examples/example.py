import sys
import numpy as np
import annsph

eos = annsph.Eos(sys.argv[1] if len(sys.argv) > 1 else "Cu.EOS.ANNp", policy="clamp")
rho = np.linspace(8000.0, 9800.0, 1000)  # kg/m^3
E = np.full_like(rho, 2e5)               # J/kg
P, T, K, inside = eos.evaluate(rho, E)   # Pa, K, Pa, bool
print(f"P {P.min():.4g} .. {P.max():.4g} Pa, T {T.min():.4g} .. {T.max():.4g} K, {inside.sum()} in the box")
E300, P300, K300, solved = eos.inverse_T(np.array([8900.0]), np.array([300.0]))
print(f"E(8900 kg/m^3, 300 K) = {E300[0]:.6g} J/kg")
