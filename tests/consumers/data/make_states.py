#!/usr/bin/python3
"""Writes states.csv: 1,000 (rho, E) states for the consumer tests, seeded. 900 inside the
training box of pipelines/eos/Cu.EOS.ANNp (sidecar), 100 outside it (up to 30 % beyond each
edge, in rho, E or both). SI units."""
import json, os, sys
import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
box = json.load(open(os.path.join(here, "../../../pipelines/eos/Cu.EOS.ANNp.json")))["training_ranges"]
rng = np.random.default_rng(20240616)
(r0, r1), (e0, e1) = box["rho"], box["E"]
rho = rng.uniform(r0, r1, 1000)
E = rng.uniform(e0, e1, 1000)
for i in range(900, 1000):
    which = i % 3
    if which in (0, 2):
        rho[i] = r0 - 0.3 * (r1 - r0) * rng.uniform() if rng.uniform() < 0.5 else r1 + 0.3 * (r1 - r0) * rng.uniform()
    if which in (1, 2):
        E[i] = e0 - 0.3 * (e1 - e0) * rng.uniform() if rng.uniform() < 0.5 else e1 + 0.3 * (e1 - e0) * rng.uniform()
with open(os.path.join(here, "states.csv"), "w") as o:
    o.write("# consumer-test states, SI units; written by make_states.py (seeded)\n")
    o.write("rho_kg_m3,E_J_kg\n")
    for r, e in zip(rho, E):
        o.write(f"{r:.17g},{e:.17g}\n")
