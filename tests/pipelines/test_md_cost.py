#!/usr/bin/env python3
"""Correctness of md_cost.py's reductions (no LAMMPS): the canonical estimators of a reference run's
samples, the blocking standard error, the local polynomial, the least-squares K, the noise measure and
the cell naming/config. SI units. Exit status 1 on a failed check."""
import json
import math
import os
import tempfile

import numpy as np

from script_checks import ROOT, check, finish, load_script

mc = load_script("md_cost")


# canonical estimators of a reference run: E = <PE>/N - E0 + 3/2 kT per mass, P = <P_vir> + N k T / V
with tempfile.TemporaryDirectory() as d:
    N, T, E0, m = 2048, 700.0, -3.54 * mc.EV, 63.546 * mc.AMU
    pe_ev, pv_bar, vol_a3 = -7000.0, 12345.0, 24000.0
    rows = [(5 * i, pe_ev + (0.5 if i % 2 else -0.5), pv_bar, T + 1.0, vol_a3) for i in range(400)]
    p = os.path.join(d, "samples.txt")
    with open(p, "w") as f:
        f.write("# TimeStep v_pe v_pv v_t v_v\n")
        for r in rows:
            f.write(" ".join(repr(float(x)) for x in r) + "\n")
    red = mc.reduce_reference(p, N, T, E0, m)
    E_exp = (pe_ev * mc.EV / N - E0 + 1.5 * mc.KB * T) / m
    P_exp = pv_bar * mc.BAR + N * mc.KB * T / (vol_a3 * 1e-30)
    check("reference E is <PE>/N - E0 + 3/2 k_B T at the thermostat's T", abs(red["E_J_per_kg"] - E_exp) < 1e-9 * abs(E_exp))
    check("reference P is <P_virial> + N k_B T / V", abs(red["P_Pa"] - P_exp) < 1e-9 * abs(P_exp))
    check("reference keeps the kinetic temperature apart", abs(red["mean_T_kin_K"] - (T + 1)) < 1e-9)

# blocking standard error of white noise is sigma / sqrt(n) (within its own scatter)
rng = np.random.default_rng(7)
x = rng.normal(0.0, 2.0, 64000)
se, nb = mc.blocking_se(x)
check("blocking s.e. of white noise ~ sigma/sqrt(n) (%.4f vs %.4f)" % (se, 2 / math.sqrt(len(x))),
      0.6 < se / (2 / math.sqrt(len(x))) < 1.6)
# a strongly correlated series (AR(1), phi 0.9) has a larger s.e. than the naive one
y = np.zeros(64000)
for i in range(1, len(y)):
    y[i] = 0.9 * y[i - 1] + rng.normal()
se_c, _ = mc.blocking_se(y)
check("blocking s.e. sees correlation (AR(1) 0.9: ~sqrt(19) x naive)", se_c > 3 * y.std() / math.sqrt(len(y)))

# local quadratic reproduces a quadratic exactly, and the noise of a smooth curve is ~0
rho = np.linspace(8000.0, 12000.0, 200)
q = 3.0 + 2e-3 * rho + 1e-7 * rho ** 2
v, lev = mc.local_poly(rho, q, 9876.5)
check("local quadratic is exact on a quadratic", abs(v - (3.0 + 2e-3 * 9876.5 + 1e-7 * 9876.5 ** 2)) < 1e-9)
check("noise of a smooth curve is ~0", mc.fit_noise(rho, q) < 1e-9)
noisy = q + rng.normal(0.0, 0.01, len(rho))
check("noise of white scatter is ~its sigma", 0.008 < mc.fit_noise(rho, noisy) < 0.013)

# least-squares K of P = K0 ln(rho / rho0) is K0 everywhere
K0 = 140e9
K = mc.bulk_modulus_ls(rho, K0 * np.log(rho / 8900.0), 20)
check("least-squares K of P = K0 ln rho is K0", np.max(np.abs(K - K0)) < 1e-6 * K0)

# cells: names and generated md configs
cfg = json.load(open(os.path.join(ROOT, "pipelines", "data", "md_cost.json")))
base = json.load(open(os.path.join(ROOT, cfg["base_preset"])))
names = [mc.cell_name(c) for c in cfg["cells"]]
check("cell names are unique", len(set(names)) == len(names))
c = mc.cell_config(cfg, base, {"repeat": 16, "strain_rate_per_s": 2.5e9, "short": {"temperatures_K": [300]}})
check("cell config: repeat, rate, short temperatures, no validation isotherms, seed kept",
      c["lattice"]["repeat"] == 16 and c["strain_rate_per_s"] == 2.5e9 and c["temperatures_K"] == [300]
      and c["validation_temperatures_K"] == [] and c["seed"] == base["seed"])
# reference inputs are deterministic and carry the density asked for
jobs = mc.reference_jobs(cfg, base, ROOT)
j = jobs[0]
inp1 = mc.reference_input(cfg, base, ROOT, j, "s.txt")
inp2 = mc.reference_input(cfg, base, ROOT, j, "s.txt")
check("reference input is deterministic", inp1 == inp2)
a = j["a_angstrom"] * 1e-10
check("reference lattice constant gives the state's density", abs(4 * base["masses_amu"][0] * mc.AMU / a ** 3 - j["rho"]) < 1e-6 * j["rho"])
seeds = [mc.reference_input(cfg, base, ROOT, jj, "s.txt").split("velocity all create")[1].split()[1] for jj in jobs]
check("every reference run has its own seed", len(set(seeds)) == len(seeds))

finish()
