#!/usr/bin/python3
"""calibrate stage: sweeps uncertain parameters of Table 1 (MODEL.md 5) over every Table A1 shot
and picks the set with the smallest combined error, mean |err L| + mean |err D|, on the fit shots.
Shots listed in --hold-out are run for every set but not used to choose it; their error is
reported separately. Writes into --out: calibration.csv (per set and shot), calibration.md,
calibration.png and best.json (chosen values, the Table 1 values they replace, errors).
Lengths mm, errors (model - experiment)/experiment."""
import argparse, csv, itertools, json, os, sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sweep
from make_scenes import shot_scene, table_rows

TABLE1 = {"A_I": 3.0, "k_A": 5.0, "V_I_m_s": 2.0, "Ys0_Pa": 30e6}  # the article's values (MODEL.md 5)

def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--table", required=True)
    ap.add_argument("--template", required=True)
    ap.add_argument("--eos", required=True)
    ap.add_argument("--sph-taylor", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--spacing", type=float, required=True, help="particle spacing of the sweep (m)")
    ap.add_argument("--param", action="append", default=[],
                    help="NAME=v1,v2,... swept (material.dislocation keys, e.g. A_I=1,2,3,4,5,6); several: full grid")
    ap.add_argument("--hold-out", default="48.5,87.0", help="impact velocities (m/s) of the held-out shots")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    a = ap.parse_args()
    if not a.param:
        a.param = ["A_I=1,2,3,4,5,6"]
    names, values = [], []
    for p in a.param:
        k, v = p.split("=", 1)
        if k not in TABLE1:
            ap.error("--param %s: not a calibratable parameter (expected one of %s)" % (k, ", ".join(TABLE1)))
        names.append(k)
        values.append([float(x) for x in v.split(",")])
    rows = table_rows(a.table)
    held = {float(v) for v in a.hold_out.split(",") if v}
    if not held <= {float(r["velocity_m_s"]) for r in rows}:
        ap.error("--hold-out %s: not all are Table A1 velocities" % a.hold_out)
    tmpl = json.load(open(a.template))
    os.makedirs(a.out, exist_ok=True)
    sets = list(itertools.product(*values))
    runs, index = [], []
    for vals in sets:
        tag = "_".join("%s%g" % (n, v) for n, v in zip(names, vals))
        for r in rows:
            s = shot_scene(tmpl, r, a.eos)
            s["description"] = "calibration %s: Table A1 shot at %s m/s" % (tag, r["velocity_m_s"])
            sweep.set_key(s, "particles.spacing_m", a.spacing)
            for n, v in zip(names, vals):
                sweep.set_key(s, "material.dislocation." + n, v)
            s["output"] = {"timeseries_every_steps": 500, "checkpoint_every_s": 0, "progress_every_s": 600}
            d = os.path.join(a.out, tag, "v" + r["velocity_m_s"])
            os.makedirs(d, exist_ok=True)
            p = os.path.join(d, "scene.json")
            if not os.path.exists(p) or json.load(open(p)) != s:
                sweep.write_json_atomic(s, p)
            runs.append((p, d))
            index.append((vals, r))
    results, ok = sweep.run_all(a.sph_taylor, runs, a.jobs)
    if not ok:
        print("calibrate: some runs failed (above); no choice made", file=sys.stderr)
        return 1
    table, per_set = [], {}
    for (vals, r), (_, d) in zip(index, runs):
        s = results[d]
        Le, De = float(r["Lf_exp_mm"]), float(r["Df_exp_mm"])
        eL = (s["final_length_mm"] - Le) / Le
        eD = (s["final_diameter_mm"] - De) / De
        v = float(r["velocity_m_s"])
        row = dict(zip(names, vals))
        row.update({"velocity_m_s": v, "held_out": int(v in held), "Lf_mm": round(s["final_length_mm"], 4),
                    "Df_mm": round(s["final_diameter_mm"], 4), "err_L": round(eL, 5), "err_D": round(eD, 5)})
        table.append(row)
        per_set.setdefault(vals, []).append(row)
    def stats(rs):
        m = lambda k: sum(abs(x[k]) for x in rs) / len(rs)
        return {"mean_abs_err_L": m("err_L"), "mean_abs_err_D": m("err_D"),
                "max_abs_err_L": max(abs(x["err_L"]) for x in rs), "max_abs_err_D": max(abs(x["err_D"]) for x in rs)}
    summary = []
    for vals, rs in per_set.items():
        fit = stats([x for x in rs if not x["held_out"]])
        ho = stats([x for x in rs if x["held_out"]]) if held else None
        summary.append((fit["mean_abs_err_L"] + fit["mean_abs_err_D"], vals, fit, ho, stats(rs)))
    summary.sort(key=lambda t: t[0])
    best = summary[0]
    tmp = os.path.join(a.out, "calibration.csv.tmp")
    with open(tmp, "w", newline="") as f:
        f.write("# calibration sweep at spacing %g m; lengths mm; err = (model - experiment)/experiment; held_out = 1: not used for the choice\n" % a.spacing)
        w = csv.DictWriter(f, fieldnames=list(table[0]))
        w.writeheader()
        w.writerows(table)
    os.replace(tmp, os.path.join(a.out, "calibration.csv"))
    chosen = dict(zip(names, best[1]))
    out = {"parameters": chosen, "table1_values": {n: TABLE1[n] for n in names},
           "moved": {n: chosen[n] - TABLE1[n] for n in names}, "fit_shots": best[2], "held_out_shots": best[3],
           "all_shots": best[4], "held_out_velocities_m_s": sorted(held), "spacing_m": a.spacing,
           "objective": "mean |err L| + mean |err D| over the fit shots"}
    sweep.write_json_atomic(out, os.path.join(a.out, "best.json"))
    with open(os.path.join(a.out, "calibration.md"), "w") as f:
        f.write("| %s | fit: mean L | fit: mean D | held-out: mean L | held-out: mean D | all: mean L | all: mean D | all: max L | all: max D |\n" % " | ".join(names))
        f.write("|" + "---|" * (len(names) + 8) + "\n")
        for _, vals, fit, ho, al in sorted(summary, key=lambda t: t[1]):
            mark = " **(chosen)**" if vals == best[1] else ""
            f.write("| %s%s | %.2f%% | %.2f%% | %s | %s | %.2f%% | %.2f%% | %.2f%% | %.2f%% |\n" % (
                " | ".join("%g" % v for v in vals), mark, 100 * fit["mean_abs_err_L"], 100 * fit["mean_abs_err_D"],
                "%.2f%%" % (100 * ho["mean_abs_err_L"]) if ho else "-", "%.2f%%" % (100 * ho["mean_abs_err_D"]) if ho else "-",
                100 * al["mean_abs_err_L"], 100 * al["mean_abs_err_D"], 100 * al["max_abs_err_L"], 100 * al["max_abs_err_D"]))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        x = [t[1][0] for t in sorted(summary, key=lambda t: t[1])]
        srt = sorted(summary, key=lambda t: t[1])
        fig, ax = plt.subplots(figsize=(6, 4))
        ax.plot(x, [100 * t[2]["mean_abs_err_L"] for t in srt], "o-", label="length, fit shots")
        ax.plot(x, [100 * t[2]["mean_abs_err_D"] for t in srt], "s-", label="diameter, fit shots")
        if held:
            ax.plot(x, [100 * t[3]["mean_abs_err_L"] for t in srt], "o--", label="length, held out")
            ax.plot(x, [100 * t[3]["mean_abs_err_D"] for t in srt], "s--", label="diameter, held out")
        ax.set_xlabel(names[0] + (" (first swept parameter)" if len(names) > 1 else ""))
        ax.set_ylabel("mean |error| vs experiment (%)")
        ax.grid(True, lw=0.3)
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(a.out, "calibration.png"), dpi=120)
    except ImportError:
        pass
    print("calibrate: chosen %s: fit mean |err| L %.2f%% D %.2f%%; held-out L %s D %s" % (
        chosen, 100 * best[2]["mean_abs_err_L"], 100 * best[2]["mean_abs_err_D"],
        "%.2f%%" % (100 * best[3]["mean_abs_err_L"]) if best[3] else "-", "%.2f%%" % (100 * best[3]["mean_abs_err_D"]) if best[3] else "-"))
    return 0

if __name__ == "__main__":
    sys.exit(main())
