#!/usr/bin/env python3
"""power_law_floor.py, the calibration's baseline of a power law fitted to the experiments: on shots that
follow power laws exactly it recovers them and scores zero, in sample and left out; a shot off the law costs
more left out than in sample; the weighted median is the exact minimiser in c; too few shots give no
baseline. Exit status 1 on a failed check."""
from script_checks import check, finish, load_script

floor = load_script("power_law_floor")
cal = load_script("calibrate")


def table(vs, dl_law, eps_law, L0=40.0, D0=8.0, bump=None):
    rows = []
    for v in vs:
        dl, eps = dl_law[0] * v ** dl_law[1], eps_law[0] * v ** eps_law[1]
        if bump and v == bump[0]:
            dl *= bump[1]
        rows.append({"velocity_m_s": str(v), "L0_exp_mm": str(L0), "D0_exp_mm": str(D0),
                     "Lf_exp_mm": repr(L0 * (1 - dl)), "Df_exp_mm": repr(D0 * (1 + eps))})
    return rows


vs = [40.0, 50.0, 75.0, 85.0, 90.0, 110.0]
exact = table(vs, (3e-6, 2.2), (1.1e-4, 1.7))
ins, cv, laws = floor.baselines(exact, 1, cal.shot_errors)
check("exponents recovered (%.4f, %.4f)" % (laws["shortening"][1], laws["radial_strain"][1]),
      abs(laws["shortening"][1] - 2.2) < 2e-4 and abs(laws["radial_strain"][1] - 1.7) < 2e-4)
st_in, st_cv = cal.stats(ins), cal.stats(cv)
check("zero error on exact laws, in sample and left out",
      max(st_in["max_abs_err_dL"], st_in["max_abs_err_eps"], st_cv["max_abs_err_dL"], st_cv["max_abs_err_eps"]) < 1e-3)
check("one score per shot and fold", len(ins) == len(vs) and len(cv) == len(vs))

bumped = table(vs, (3e-6, 2.2), (1.1e-4, 1.7), bump=(85.0, 1.3))
ins, cv, _ = floor.baselines(bumped, 1, cal.shot_errors)
a, b = cal.stats(ins)["mean_abs_err_dL"], cal.stats(cv)["mean_abs_err_dL"]
check("a shot 30 %% off the law: left out %.5f no better than in sample %.5f > 0" % (b, a), b >= a - 1e-12 and a > 0.01)
check("the law follows the majority (median), not the outlier",
      sorted(abs(x["err_dL"]) for x in ins)[len(vs) // 2 - 1] < 1e-3)

a3 = [1.0, 2.0, 4.0]
cost = lambda c: sum(abs(c * x - 1) for x in a3)
c3 = floor._best_c(a3)
check("weighted median minimises sum |c a - 1| (c = %g)" % c3,
      abs(c3 - 0.25) < 1e-12 and all(cost(c3) <= cost(c3 + d) for d in (-0.01, 0.01, 0.2, -0.2)))
check("fewer than three shots: no baseline", floor.baselines(exact[:2], 1, cal.shot_errors) is None)
ins, cv, _ = floor.baselines(exact[:3], 2, cal.shot_errors)
check("leave-k-out needs two shots to fit: none with k = 2 of 3", cv == [] and len(ins) == 3)
finish()
