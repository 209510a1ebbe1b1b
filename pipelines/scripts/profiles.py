#!/usr/bin/python3
"""profiles stage: the model's final profile D(z) for each Table A1 shot, from the runs of reproduce.py
(each run's profile.csv, solver/shot/profile_csv.*), with the experiment's final Df and Lf and the
article's model values marked; and a table of what else the model predicts that an experiment could
check: the time to rest, the peak radial strain rate at the face, the height of the plastic zone.
Reads --runs/VARIANT/vV/seedS/{summary.json,profile.csv,timeseries.csv}; writes into --out:
profiles.png, profiles.md, profiles.csv. Lengths mm, times us, strain rates 1/s."""
import argparse, csv, json, os, statistics, sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sweep
from make_scenes import table_rows

ESTIMATORS = (("centre", "diameter_centre_radius_m"), ("caliper", "diameter_mean_caliper_m"),
              ("area", "diameter_hull_area_m"))
PLASTIC_STRAIN = 0.005  # the plastic zone: the planes whose caliper diameter exceeds D0 by this fraction
SETTLED = 0.99          # "time to rest": when the length has gone this fraction of its final shortening


def read_profile(path):
    with open(path) as f:
        rows = list(csv.DictReader(l for l in f if not l.startswith("#")))
    return [{k: float(v) for k, v in r.items()} for r in rows]


def face_check_word(summary):
    """sph-taylor's verdict on whether the face is a footprint (summary.json face_check): ok, or what is wrong
    (lifted, flange, flared, joined by '+'); '-' for a summary from before the check."""
    c = summary.get("face_check")
    if c is None:
        return "-"
    if c["ok"]:
        return "ok"
    signs = (("lifted", c["lifted"]), ("flange", c["flanged"]), ("flared", c.get("flared", False)))
    return "+".join(w for w, on in signs if on)


def settle_time(ts_path, L0, Lf):
    """First time (s) at which the length is within (1 - SETTLED) of the final shortening of Lf."""
    with open(ts_path) as f:
        rows = list(csv.DictReader(l for l in f if not l.startswith("#")))
    target = L0 - SETTLED * (L0 - Lf)
    prev = None
    for r in rows:
        t, L = float(r["time_s"]), float(r["length_m"])
        if L <= target:  # linear between the two samples around the crossing (the series is sampled every few steps)
            if prev is None or prev[1] == L:
                return t
            return prev[0] + (t - prev[0]) * (prev[1] - target) / (prev[1] - L)
        prev = (t, L)
    return float("nan")


def mean_spread(xs):
    xs = [x for x in xs if x == x]
    if not xs:
        return float("nan"), float("nan")
    return statistics.fmean(xs), (max(xs) - min(xs)) / 2 if len(xs) > 1 else 0.0


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--table", required=True)
    ap.add_argument("--runs", required=True, help="reproduce.py's --out")
    ap.add_argument("--variant", default="article")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    shots = []
    for r in table_rows(a.table):
        d = os.path.join(a.runs, a.variant, "v" + r["velocity_m_s"])
        seeds = sorted(s for s in (os.listdir(d) if os.path.isdir(d) else [])
                       if os.path.exists(os.path.join(d, s, "summary.json")) and os.path.exists(os.path.join(d, s, "profile.csv")))
        runs = []
        for s in seeds:
            summ = json.load(open(os.path.join(d, s, "summary.json")))
            L0 = summ["initial_length_mm"] * 1e-3
            Lf = summ["final_length_mm"] * 1e-3
            prof = read_profile(os.path.join(d, s, "profile.csv"))
            D0 = summ["initial_diameter_mm"] * 1e-3
            plastic = [p["z_m"] for p in prof if p["diameter_mean_caliper_m"] > D0 * (1 + PLASTIC_STRAIN)]
            ts = os.path.join(d, s, "timeseries.csv")
            runs.append({"seed": s, "summary": summ, "profile": prof,
                         "t_rest_us": summ["stop_time_s"] * 1e6,
                         "t_settle_us": settle_time(ts, L0, Lf) * 1e6 if os.path.exists(ts) else float("nan"),
                         "rate": summ["peak_radial_strain_rate_face_per_s"],
                         "z_plastic_mm": (max(plastic) if plastic else 0.0) * 1e3})
        if runs:
            shots.append((r, runs))
    if not shots:
        print("profiles: no finished runs with profile.csv under %s" % os.path.join(a.runs, a.variant), file=sys.stderr)
        return 1
    os.makedirs(a.out, exist_ok=True)
    table = []
    for r, runs in shots:
        row = {"velocity_m_s": r["velocity_m_s"], "seeds": len(runs)}
        for key in ("t_rest_us", "t_settle_us", "rate", "z_plastic_mm"):
            row[key], row[key + "_spread"] = mean_spread([x[key] for x in runs])
        row["Lf_mm"], _ = mean_spread([x["summary"]["final_length_mm"] for x in runs])
        row["Df_caliper_mm"], _ = mean_spread([x["summary"]["final_face_diameter_estimators_mm"]["mean_caliper"] for x in runs])
        row["Lf_exp_mm"], row["Df_exp_mm"] = float(r["Lf_exp_mm"]), float(r["Df_exp_mm"])
        table.append(row)
    sweep.write_csv_atomic(table, os.path.join(a.out, "profiles.csv"),
                           "model predictions per shot (pipelines/scripts/profiles.py), mean and half range over seeds; "
                           "times us, rate 1/s, lengths mm")
    md = ["# Model profiles and further predictions", "",
          "Runs: `%s/%s` (reproduce.py). Per shot, mean +- half range over the seeds. t_rest: when the kinetic "
          "energy falls below the scene's stop fraction (summary stop_time_s); t_%d: when the length has gone %d %% "
          "of its final shortening (timeseries, linear between its samples); peak rate: the largest radial strain rate (L_xx + L_yy)/2 of "
          "a face particle over the run (summary); z_plastic: the highest lattice plane whose caliper "
          "diameter exceeds D0 by %.1f %% (profile.csv)." % (a.runs, a.variant, 100 * SETTLED, 100 * SETTLED,
                                                                 100 * PLASTIC_STRAIN), "",
          "| v m/s | seeds | Lf model | Lf exp | Df model (caliper) | Df exp | t_rest us | t_%d us | peak face rate 1/s | z_plastic mm |" % (100 * SETTLED),
          "|---|---|---|---|---|---|---|---|---|---|"]
    for t in table:
        md.append("| %s | %d | %.3f | %.2f | %.3f | %.3f | %.1f +- %.1f | %.1f +- %.1f | %.3g +- %.2g | %.2f +- %.2f |" % (
            t["velocity_m_s"], t["seeds"], t["Lf_mm"], t["Lf_exp_mm"], t["Df_caliper_mm"], t["Df_exp_mm"],
            t["t_rest_us"], t["t_rest_us_spread"], t["t_settle_us"], t["t_settle_us_spread"], t["rate"], t["rate_spread"],
            t["z_plastic_mm"], t["z_plastic_mm_spread"]))
    open(os.path.join(a.out, "profiles.md"), "w").write("\n".join(md) + "\n")
    print("\n".join(md))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("profiles: matplotlib missing, no png", file=sys.stderr)
        return 0
    n = len(shots)
    cols = 3
    rows_ = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows_, cols, figsize=(11, 3.0 * rows_), squeeze=False)
    for ax, (r, runs) in zip(axes.flat, shots):
        for k, x in enumerate(runs):
            z = [p["z_m"] * 1e3 for p in x["profile"]]
            ax.plot(z, [p["diameter_mean_caliper_m"] * 1e3 for p in x["profile"]], "-", lw=0.8, color="C0",
                    label="model, caliper (%d seeds)" % len(runs) if k == 0 else None)
            if k == 0:
                ax.plot(z, [p["diameter_centre_radius_m"] * 1e3 for p in x["profile"]], ":", lw=0.8, color="C2",
                        label="model, centre (seed 1)")
        Lfe, Dfe = float(r["Lf_exp_mm"]), float(r["Df_exp_mm"])
        Lfm, Dfm = float(r["Lf_model_mm"]), float(r["Df_model_mm"])
        ax.plot([0], [Dfe], "s", color="C3", ms=6, label="experiment Df")
        ax.axvline(Lfe, color="C3", ls="--", lw=0.8, label="experiment Lf")
        ax.plot([0], [Dfm], "^", color="k", ms=5, label="article model Df")
        ax.axvline(Lfm, color="k", ls=":", lw=0.8, label="article model Lf")
        ax.axhline(float(r["D0_model_mm"]), color="gray", lw=0.5)
        ax.set_title("%s m/s" % r["velocity_m_s"], fontsize=9)
        ax.set_xlim(-0.5, float(r["L0_model_mm"]) + 0.5)
        ax.set_xlabel("z (mm)", fontsize=8); ax.set_ylabel("D (mm)", fontsize=8)
        ax.tick_params(labelsize=7); ax.grid(True, lw=0.3)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    axes.flat[0].legend(fontsize=6, loc="upper right")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "profiles.png"), dpi=110)
    return 0


if __name__ == "__main__":
    import cli
    sys.exit(cli.run(main))
