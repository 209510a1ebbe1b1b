#!/usr/bin/python3
"""calibrate stage: sweeps uncertain parameters of Table 1 and the model's reading choices
(docs/model.md) over every Table A1 shot and orientation seed, and chooses the set with the
smallest error in what the experiment measures: shortening dL = L0 - Lf and radial strain
eps = Df/D0 - 1 (objective: mean |rel. err dL| + mean |rel. err eps| over the shots, each shot's
values averaged over the seeds). Lf and Df errors are reported beside them, with three baselines in
every table: a rigid rod (no deformation), the article's own model (Table A1), and a power law of velocity
fitted to the experiments themselves (power_law_floor.py: in sample and cross-validated, the floor the
experiments' scatter leaves).
The choice is cross-validated: for leave-k-out folds over the nine shots, the set chosen on the
others is scored on the k left out; the cross-validated error is the mean over the folds. Shots
in --hold-out are also kept out of the final choice and scored separately.
Writes into --out: calibration.csv (per set, shot and seed), calibration.md, calibration.png and
best.json. Lengths mm; errors (model - experiment)/experiment."""
import argparse, csv, itertools, json, os, statistics, sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import power_law_floor
import sweep
from make_scenes import shot_scene, table_rows

# Calibratable keys: the scene key each sets and the article's value (Table 1, docs/model.md).
PARAMS = {
    "A_I": ("material.dislocation.A_I", 3.0),
    "k_A": ("material.dislocation.k_A", 5.0),
    "V_I_m_s": ("material.dislocation.V_I_m_s", 2.0),
    "Ys0_Pa": ("material.dislocation.Ys0_Pa", 30e6),
    "B0_Pa_s": ("material.dislocation.B0_Pa_s", 0.45e-5),
    "B1_Pa_s_per_K": ("material.dislocation.B1_Pa_s_per_K", 2.5e-8),
    "rhoI0_m2": ("material.dislocation.rhoI0_m2", 1e13),
    "rhoI0_per_system": ("material.dislocation.rhoI0_per_system", True),
    "multiplication_force": ("material.dislocation.multiplication_force", "effective"),
    "kernel_normalisation": ("kernel_normalisation", "lattice"),
    "velocity_gradient": ("velocity_gradient", "article"),
    # not the article's (docs/model.md §3.3, (18b)): off while the melting temperature is 0
    "softening_melt_K": ("material.dislocation.softening_melt_K", 0.0),
    "softening_exponent": ("material.dislocation.softening_exponent", 1.09),
}
DIAMETER_KEYS = {"centre": None, "caliper": "mean_caliper", "area": "hull_area"}

def parse_value(text):
    try:
        return json.loads(text)
    except ValueError:
        return text  # a bare word such as effective

def diameter_of(summary, which):
    k = DIAMETER_KEYS[which]
    return summary["final_diameter_mm"] if k is None else summary["final_face_diameter_estimators_mm"][k]

def shot_errors(Lf, Df, r, L0=None, D0=None):
    """Errors of a rod that started at L0, D0 (default: the experiment's) against the experiment."""
    L0e, D0e, Le, De = float(r["L0_exp_mm"]), float(r["D0_exp_mm"]), float(r["Lf_exp_mm"]), float(r["Df_exp_mm"])
    L0, D0 = L0 or L0e, D0 or D0e
    dLe, epse = L0e - Le, De / D0e - 1
    return {"err_L": (Lf - Le) / Le, "err_D": (Df - De) / De,
            "err_dL": ((L0 - Lf) - dLe) / dLe, "err_eps": ((Df / D0 - 1) - epse) / epse}

def stats(rs):
    m = lambda k: statistics.fmean(abs(x[k]) for x in rs)
    out = {"mean_abs_err_%s" % k: m("err_" + k) for k in ("dL", "eps", "L", "D")}
    out.update({"max_abs_err_%s" % k: max(abs(x["err_" + k]) for x in rs) for k in ("dL", "eps", "L", "D")})
    return out

def objective(st):
    return st["mean_abs_err_dL"] + st["mean_abs_err_eps"]

def final_state_of(head):
    """The final-length state a calibration.csv's comment line names (files before the key: at rest)."""
    return "unloaded" if "final length unloaded" in head else "rest"

def included_rows(path, names, seeds, spacing, diameter, rows, final_state="rest"):
    """(vals, table row, seed, Lf, Df) of an earlier sweep's calibration.csv, for the sets over `names`."""
    with open(path) as f:
        head = f.readline()
        body = list(csv.DictReader(f))
    words = head.split()
    try:
        sp, di = float(words[words.index("spacing") + 1]), words[words.index("estimator") + 1].rstrip(";")
    except (ValueError, IndexError):
        raise ValueError("line 1: expected the comment calibrate.py writes (spacing, diameter estimator)")
    if abs(sp - spacing) > 1e-12 or di != diameter:
        raise ValueError("spacing %g m, diameter %s: this sweep is at %g m, %s" % (sp, di, spacing, diameter))
    if final_state_of(head) != final_state:
        raise ValueError("final length %s: this sweep takes it %s" % (final_state_of(head), final_state))
    by_v = {float(r["velocity_m_s"]): r for r in rows}
    fixed = {"velocity_m_s", "seed", "held_out", "Lf_mm", "Df_mm", "err_L", "err_D", "err_dL", "err_eps"}
    value = lambda t: {"True": True, "False": False}.get(t, parse_value(t))  # csv writes Python's booleans
    out = []
    for i, x in enumerate(body, start=3):
        other = [k for k in x if k not in fixed and k not in names]
        for k in other:
            if k not in PARAMS:
                raise ValueError("line %d: column %s is not a calibratable key" % (i, k))
            if value(x[k]) != PARAMS[k][1]:
                raise ValueError("line %d: %s = %s, which this sweep neither sweeps nor leaves at Table 1's %s" % (
                    i, k, x[k], PARAMS[k][1]))
        vals = tuple(value(x[n]) if n in x else PARAMS[n][1] for n in names)
        seed, v = int(x["seed"]), float(x["velocity_m_s"])
        if seed in seeds and v in by_v:
            out.append((vals, by_v[v], seed, float(x["Lf_mm"]), float(x["Df_mm"])))
    return out

def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--table", required=True)
    ap.add_argument("--template", required=True)
    ap.add_argument("--eos", required=True)
    ap.add_argument("--sph-taylor", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--spacing", type=float, required=True, help="particle spacing of the sweep (m)")
    ap.add_argument("--param", action="append", default=[],
                    help="NAME=v1,v2,... swept; several: full grid. NAME one of: " + ", ".join(PARAMS))
    ap.add_argument("--seeds", default="1", help="orientation seeds, each set and shot is run with each")
    ap.add_argument("--diameter", choices=sorted(DIAMETER_KEYS), default="centre",
                    help="face-diameter estimator used for Df (solver/measure/footprint.hpp)")
    ap.add_argument("--hold-out", default="48.5,87.0", help="impact velocities (m/s) kept out of the final choice")
    ap.add_argument("--cv-k", type=int, default=1, help="leave-k-out cross-validation over the shots (0: none)")
    ap.add_argument("--include", action="append", default=[],
                    help="calibration.csv of an earlier sweep at the same spacing and diameter estimator: its runs "
                         "(of the sets and seeds swept here, or other sets) join the choice and the cross-validation "
                         "and are not run again (a key it lacks has Table 1's value)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--final-state", choices=("rest", "unloaded"), default="rest",
                    help="the state the final length is taken in (scene time/final_state, docs/model.md §9): at rest "
                         "on the anvil, or the free rod's mean after the rebound (what the experiments measure)")
    a = ap.parse_args()
    if not a.param:
        a.param = ["A_I=1,2,3,4,5,6"]
    names, values = [], []
    for p in a.param:
        k, eq, v = p.partition("=")
        if k not in PARAMS or not eq:
            ap.error("--param %s: expected NAME=v1,v2,... with NAME one of %s" % (p, ", ".join(PARAMS)))
        names.append(k)
        values.append([parse_value(x) for x in v.split(",")])
    seeds = [int(s) for s in a.seeds.split(",") if s]
    rows = table_rows(a.table)
    held = {float(v) for v in a.hold_out.split(",") if v}
    if not held <= {float(r["velocity_m_s"]) for r in rows}:
        ap.error("--hold-out %s: not all are Table A1 velocities" % a.hold_out)
    tmpl = json.load(open(a.template))
    if tmpl.get("time", {}).get("final_state", a.final_state) != a.final_state:
        ap.error("--template %s: /time/final_state is %s, --final-state %s: say it once, with --final-state" % (
            a.template, tmpl["time"]["final_state"], a.final_state))
    os.makedirs(a.out, exist_ok=True)
    state_words = "unloaded" if a.final_state == "unloaded" else "at rest"  # the files' comment lines
    sets = list(itertools.product(*values))
    # an earlier sweep's runs: used as they are, not run again
    included = []
    for path in a.include:
        try:
            included += included_rows(path, names, seeds, a.spacing, a.diameter, rows, a.final_state)
        except ValueError as e:
            ap.error("--include %s: %s" % (path, e))
    provided, unique = set(), []
    for x in included:  # the first file that has a run gives it
        key = (x[0], float(x[1]["velocity_m_s"]), x[2])
        if key not in provided:
            provided.add(key)
            unique.append(x)
    included = unique
    runs, index = [], []
    for vals in sets:
        # the state is in the folder's name, so that a sweep taken the other way keeps its runs
        tag = "_".join("%s%s" % (n, v) for n, v in zip(names, vals)) + ("_unloaded" if a.final_state == "unloaded" else "")
        for r in rows:
            for seed in seeds:
                if (vals, float(r["velocity_m_s"]), seed) in provided:
                    continue
                s = shot_scene(tmpl, r, a.eos)
                s["description"] = "calibration %s: Table A1 shot at %s m/s, seed %d" % (tag, r["velocity_m_s"], seed)
                sweep.set_key(s, "particles.spacing_m", a.spacing)
                if a.final_state == "unloaded":
                    sweep.set_key(s, "time.final_state", "unloaded")
                s["orientation_seed"] = seed
                for n, v in zip(names, vals):
                    sweep.set_key(s, PARAMS[n][0], v)
                s["output"] = {"timeseries_every_steps": 500, "snapshot_every_s": 0, "checkpoint_every_s": 0,
                               "progress_every_s": 600}
                # seed 1 runs in the shot's folder, others beside it: a sweep grown from one seed to several
                # reuses the runs it has
                d = os.path.join(a.out, tag, "v" + r["velocity_m_s"], *([] if seed == 1 else ["seed%d" % seed]))
                p = sweep.write_scene(s, d)
                runs.append((p, d))
                index.append((vals, r, seed))
    results, ok = sweep.run_all(a.sph_taylor, runs, a.jobs)
    if not ok:
        print("calibrate: some runs failed (above); no choice made", file=sys.stderr)
        return 1
    table, per_shot = [], {}
    def record(vals, r, seed, Lf, Df):
        v = float(r["velocity_m_s"])
        row = dict(zip(names, vals))
        row.update({"velocity_m_s": v, "seed": seed, "held_out": int(v in held), "Lf_mm": round(Lf, 4), "Df_mm": round(Df, 4)})
        row.update({k: round(e, 5) for k, e in shot_errors(Lf, Df, r).items()})
        table.append(row)
        per_shot.setdefault(vals, {}).setdefault(v, (r, []))[1].append((Lf, Df))
    for (vals, r, seed), (_, d) in zip(index, runs):
        s = results[d]
        if a.final_state == "unloaded" and s.get("final_length_state") != "unloaded":
            print("calibrate: %s: %s before one free period after the rod left the anvil: its final length is not "
                  "unloaded; raise time/end_time_s in the template" % (d, s.get("end_reason")), file=sys.stderr)
            return 1
        record(vals, r, seed, s["final_length_mm"], diameter_of(s, a.diameter))
    for vals, r, seed, Lf, Df in included:
        if vals not in sets:
            sets.append(vals)
        record(vals, r, seed, Lf, Df)
    incomplete = [vals for vals in sets if len(per_shot.get(vals, {})) != len(rows)]
    if incomplete:
        ap.error("sets without all %d shots (an --include lacks some): %s" % (len(rows), incomplete))
    # per set: one row per shot, Lf and Df averaged over the seeds, with their spread
    shots_of = {}
    for vals, by_v in per_shot.items():
        rs = []
        for v, (r, lds) in by_v.items():
            Lf, Df = statistics.fmean(x[0] for x in lds), statistics.fmean(x[1] for x in lds)
            e = shot_errors(Lf, Df, r)
            e.update({"velocity_m_s": v, "Lf_mm": Lf, "Df_mm": Df,
                      "Lf_spread_mm": (max(x[0] for x in lds) - min(x[0] for x in lds)) / 2,
                      "Df_spread_mm": (max(x[1] for x in lds) - min(x[1] for x in lds)) / 2})
            rs.append(e)
        shots_of[vals] = rs
    velocities = [float(r["velocity_m_s"]) for r in rows]
    def choose(keep):
        return min(sets, key=lambda vals: objective(stats([x for x in shots_of[vals] if x["velocity_m_s"] in keep])))
    # leave-k-out cross-validation over all shots (the hold-out is a separate, final check)
    cv_rows = []
    if a.cv_k > 0 and len(sets) > 1:
        for out_set in itertools.combinations(velocities, a.cv_k):
            vals = choose(set(velocities) - set(out_set))
            cv_rows += [dict(x, chosen=vals) for x in shots_of[vals] if x["velocity_m_s"] in out_set]
    fit_v = set(velocities) - held
    best = choose(fit_v)
    fit = stats([x for x in shots_of[best] if x["velocity_m_s"] in fit_v])
    ho = stats([x for x in shots_of[best] if x["velocity_m_s"] in held]) if held else None
    allst = stats(shots_of[best])
    cv = stats(cv_rows) if cv_rows else None
    rigid = stats([shot_errors(float(r["L0_exp_mm"]), float(r["D0_exp_mm"]), r) for r in rows])
    # the article's model started from its own L0 (40.2 mm, not the experiment's 40.0)
    article = stats([shot_errors(float(r["Lf_model_mm"]), float(r["Df_model_mm"]), r, float(r["L0_model_mm"]),
                                 float(r["D0_model_mm"])) for r in rows])
    floor = power_law_floor.baselines(rows, a.cv_k, shot_errors)
    law_in, law_cv = (stats(floor[0]), stats(floor[1]) if floor[1] else None) if floor else (None, None)
    # experimental scatter: the shots within 1 m/s of each other (84.7-87.7 m/s cluster) in shortening
    near = [r for r in rows if abs(float(r["velocity_m_s"]) - 87.0) <= 1.0]
    dLs = [float(r["L0_exp_mm"]) - float(r["Lf_exp_mm"]) for r in near]
    epss = [float(r["Df_exp_mm"]) / float(r["D0_exp_mm"]) - 1 for r in near]
    scatter = {"velocities_m_s": [float(r["velocity_m_s"]) for r in near],
               "shortening_half_range_rel": (max(dLs) - min(dLs)) / 2 / statistics.fmean(dLs) if near else None,
               "radial_strain_half_range_rel": (max(epss) - min(epss)) / 2 / statistics.fmean(epss) if near else None}
    tmp = os.path.join(a.out, "calibration.csv.tmp")
    with open(tmp, "w", newline="") as f:
        f.write("# calibration sweep at spacing %g m, diameter estimator %s; final length %s; lengths mm; err = (model - experiment)/experiment; "
                "dL = L0 - Lf, eps = Df/D0 - 1; held_out = 1: not used for the final choice\n" % (
                    a.spacing, a.diameter, state_words))
        w = csv.DictWriter(f, fieldnames=list(table[0]))
        w.writeheader()
        w.writerows(table)
    os.replace(tmp, os.path.join(a.out, "calibration.csv"))
    chosen = dict(zip(names, best))
    out = {"parameters": chosen, "table1_values": {n: PARAMS[n][1] for n in names}, "fit_shots": fit, "held_out_shots": ho,
           "all_shots": allst, "cross_validated": cv, "cv_k": a.cv_k, "rigid_rod": rigid, "article_model": article,
           "experimental_scatter": scatter,
           "power_law_fitted_to_experiments": {"in_sample": law_in, "cross_validated": law_cv,
                                               "dL_over_L0": dict(zip(("c", "n"), floor[2]["shortening"])),
                                               "eps": dict(zip(("c", "n"), floor[2]["radial_strain"])),
                                               "velocity_unit": "m/s"} if floor else None, "held_out_velocities_m_s": sorted(held), "spacing_m": a.spacing,
           "seeds": seeds, "diameter_estimator": a.diameter, "final_length_state": a.final_state,
           "objective": "mean |err dL| + mean |err eps| over the fit shots (dL = L0 - Lf, eps = Df/D0 - 1), seed-averaged"}
    sweep.write_json_atomic(out, os.path.join(a.out, "best.json"))
    pct = lambda st, k: "%.1f%%" % (100 * st[k]) if st else "-"
    with open(os.path.join(a.out, "calibration.md"), "w") as f:
        f.write("Errors against the experiments (mean |error| over shots; Df by the `%s` estimator; %d seed(s) per shot; "
                "spacing %g m; final length %s).\n\n" % (a.diameter, len(seeds), a.spacing, state_words))
        L0_of = {float(r["velocity_m_s"]): float(r["L0_exp_mm"]) for r in rows}
        def exponent(rs):  # n of dL/L0 = c v^n over the shots, the measure of the power-law baseline
            y = [1 - x["Lf_mm"] / L0_of[x["velocity_m_s"]] for x in rs]
            if len(rs) < 2 or min(y) <= 0:  # a shot that did not shorten has no power law
                return "-"
            return "%.2f" % power_law_floor.fit([x["velocity_m_s"] for x in rs], y)[1]
        f.write("| %s | fit: dL | fit: eps | all: dL | all: eps | all: Lf | all: Df | all: max dL | all: max eps | n |\n" % " | ".join(names))
        f.write("|" + "---|" * (len(names) + 9) + "\n")
        for vals in sorted(sets, key=str):
            st = stats(shots_of[vals])
            ft = stats([x for x in shots_of[vals] if x["velocity_m_s"] in fit_v])
            mark = " **(chosen)**" if vals == best else ""
            f.write("| %s%s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n" % (
                " | ".join(str(v) for v in vals), mark, pct(ft, "mean_abs_err_dL"), pct(ft, "mean_abs_err_eps"),
                pct(st, "mean_abs_err_dL"), pct(st, "mean_abs_err_eps"), pct(st, "mean_abs_err_L"), pct(st, "mean_abs_err_D"),
                pct(st, "max_abs_err_dL"), pct(st, "max_abs_err_eps"), exponent(shots_of[vals])))
        article_n = "%.2f" % power_law_floor.fit([float(r["velocity_m_s"]) for r in rows],
                                                 [1 - float(r["Lf_model_mm"]) / float(r["L0_model_mm"]) for r in rows])[1]
        law_n = "%.2f" % floor[2]["shortening"][1] if floor else ""
        for label, st, n in (("rigid rod (no deformation)", rigid, ""), ("the article's model (Table A1)", article, article_n),
                             ("power law fitted to the experiments, in sample", law_in, law_n),
                             ("the same, leave-%d-out" % a.cv_k, law_cv, "")):
            if st is None:
                continue
            f.write("| %s%s | | | %s | %s | %s | %s | %s | %s | %s |\n" % (label, " |" * (len(names) - 1), pct(st, "mean_abs_err_dL"),
                    pct(st, "mean_abs_err_eps"), pct(st, "mean_abs_err_L"), pct(st, "mean_abs_err_D"),
                    pct(st, "max_abs_err_dL"), pct(st, "max_abs_err_eps"), n))
        f.write("\nChosen on the fit shots: %s. Held out (%s m/s): dL %s, eps %s. " % (
            chosen, ", ".join("%g" % v for v in sorted(held)), pct(ho, "mean_abs_err_dL"), pct(ho, "mean_abs_err_eps")))
        if cv:
            f.write("Leave-%d-out cross-validated (each shot scored by the set chosen without it): dL %s, eps %s, Lf %s, Df %s. " % (
                a.cv_k, pct(cv, "mean_abs_err_dL"), pct(cv, "mean_abs_err_eps"), pct(cv, "mean_abs_err_L"), pct(cv, "mean_abs_err_D")))
        if near:
            f.write("Experimental scatter (%s m/s): shortening +-%.0f%%, radial strain +-%.0f%% about their mean." % (
                ", ".join("%g" % v for v in scatter["velocities_m_s"]), 100 * scatter["shortening_half_range_rel"],
                100 * scatter["radial_strain_half_range_rel"]))
        f.write(" Column n: the exponent of dL/L0 = c v^n fitted to a set's shots (the experiments': %s)." % (
            "%.2f" % floor[2]["shortening"][1] if floor else "-"))
        if floor:
            f.write(" Power laws fitted to the experiments (the baseline rows): dL/L0 = %.3g v^%.2f, eps = %.3g v^%.2f (v in m/s)." % (
                floor[2]["shortening"] + floor[2]["radial_strain"]))
        f.write("\n\nPer shot, chosen set (seed mean +- half range):\n\n| v m/s | Lf mm | Df mm | err dL | err eps | err Lf | err Df |\n|---|---|---|---|---|---|---|\n")
        for x in sorted(shots_of[best], key=lambda x: x["velocity_m_s"]):
            f.write("| %g | %.3f +- %.3f | %.3f +- %.3f | %+.1f%% | %+.1f%% | %+.2f%% | %+.2f%% |\n" % (
                x["velocity_m_s"], x["Lf_mm"], x["Lf_spread_mm"], x["Df_mm"], x["Df_spread_mm"], 100 * x["err_dL"],
                100 * x["err_eps"], 100 * x["err_L"], 100 * x["err_D"]))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        srt = sorted(sets, key=str)
        x = list(range(len(srt)))
        fig, ax = plt.subplots(figsize=(6.5, 4))
        for key, mk, lab in (("mean_abs_err_dL", "o-", "shortening"), ("mean_abs_err_eps", "s-", "radial strain")):
            ax.plot(x, [100 * stats(shots_of[v])[key] for v in srt], mk, label=lab + ", all shots")
            ax.axhline(100 * article[key], ls=":", color="gray")
        ax.set_xticks(x, ["\n".join(str(v) for v in vals) for vals in srt], fontsize=6)
        ax.set_xlabel(", ".join(names) + " (dotted: the article's model)")
        ax.set_ylabel("mean |error| vs experiment (%)")
        ax.grid(True, lw=0.3)
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(a.out, "calibration.png"), dpi=120)
    except ImportError:
        pass
    print("calibrate: chosen %s: fit dL %s eps %s; held-out dL %s eps %s; cross-validated dL %s eps %s" % (
        chosen, pct(fit, "mean_abs_err_dL"), pct(fit, "mean_abs_err_eps"), pct(ho, "mean_abs_err_dL"),
        pct(ho, "mean_abs_err_eps"), pct(cv, "mean_abs_err_dL"), pct(cv, "mean_abs_err_eps")))
    return 0

if __name__ == "__main__":
    import cli
    sys.exit(cli.run(main))
