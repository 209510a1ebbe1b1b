#!/usr/bin/python3
"""verify stage: the j2 Taylor bar (solver/scenes/j2_copper_227.json: 32.4 x 6.4 mm copper at
227 m/s, E 117 GPa, nu 0.35, yield 0.4 GPa, linear hardening 0.1 GPa) against converged
finite-element results, as a convergence study in the particle spacing h with the leapfrog step,
plus variants at one spacing that switch one treatment each (velocity gradient, kernel
normalisation, CFL) to see what moves the result. Final length L and footprint radius R = D/2 by
each face-diameter estimator; Richardson extrapolation from the three finest spacings.
Writes into --out: verify.csv, verify.md, verify.png. Resumable. Lengths mm."""
import argparse, csv, json, os, sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sweep

# Converged finite-element results quoted for this benchmark (final length, footprint radius), mm.
FEM_L = (21.42, 21.48)
FEM_R = (7.12, 7.28)
ESTIMATORS = (("centre", None), ("caliper", "mean_caliper"), ("area", "hull_area"))

def run_key(tag, h):
    """A run's identity across verify.csv files: its name and its spacing (m), rounded as the csv writes it in mm."""
    return tag, round(h * 1e3, 9)

def richardson(hs, ys):
    """From the three finest (h, y): observed order p and the extrapolated y(0); p from the ratio of
    successive differences (any spacing ratios, solved by bisection); (None, why) when no order in 0.05-6 fits."""
    (h1, y1), (h2, y2), (h3, y3) = sorted(zip(hs, ys))[:3]  # h1 finest
    d21, d32 = y2 - y1, y3 - y2
    if d21 == 0 or d32 == 0 or d21 * d32 < 0:
        return None, "not monotone in h"
    f = lambda p: (h3 ** p - h2 ** p) / (h2 ** p - h1 ** p) - d32 / d21
    lo, hi = 0.05, 6.0
    if f(lo) * f(hi) > 0:
        return None, ("monotone, but its differences do not shrink as a power of h would (ratio %.2f): not yet in "
                      "the asymptotic range" % (d32 / d21))
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if f(lo) * f(mid) > 0 else (lo, mid)
    p = 0.5 * (lo + hi)
    c = d21 / (h2 ** p - h1 ** p)
    return p, y1 - c * h1 ** p

def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--template", required=True)
    ap.add_argument("--sph-taylor", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--spacings", default="8e-4,5.7e-4,4e-4,2.8e-4", help="particle spacings (m)")
    ap.add_argument("--cfl", type=float, default=0.3)
    ap.add_argument("--variant-spacing", type=float, default=4e-4)
    ap.add_argument("--variants", default="velocity_gradient=\"corrected\";velocity_gradient=\"consistent\";"
                    "kernel_normalisation=\"none\";time.cfl=0.1",
                    help="KEY=JSON;... each run once at --variant-spacing")
    ap.add_argument("--series", action="append", default=[],
                    help="NAME:KEY=JSON;KEY=JSON: another convergence series at every spacing (e.g. the total-Lagrangian "
                         "formulation), with its own table and extrapolation")
    ap.add_argument("--series-spacings", dest="series_spacings", default="",
                    help="the spacings (m) of the --series runs (default: --spacings)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--threads", type=int, default=1, help="OpenMP threads per run (for a finest spacing run alone)")
    ap.add_argument("--import-csv", dest="import_csv", action="append", default=[],
                    help="an earlier verify.csv: its rows stand in for runs of the same name and spacing that have no "
                         "summary here (not run again; the caller vouches that they ran the same scene)")
    a = ap.parse_args()
    tmpl = json.load(open(a.template))
    hs = [float(x) for x in a.spacings.split(",") if x]
    imported = {}
    for path in a.import_csv:
        with open(path) as f:
            numbered = [(n, l) for n, l in enumerate(f, start=1) if not l.startswith("#")]
            for (i, _), t in zip(numbered[1:], csv.DictReader(l for _, l in numbered)):
                try:
                    imported.setdefault(run_key(t["run"], float(t["h_mm"]) / 1e3), ({
                        "run": t["run"], "h_mm": float(t["h_mm"]), "particles": int(t["particles"]),
                        "L_mm": float(t["L_mm"]), "end_reason": t["end_reason"], "energy_error": float(t["energy_error"]),
                        "wall_s": float(t["wall_s"]),
                        **{"R_%s_mm" % name: float(t["R_%s_mm" % name]) for name, _ in ESTIMATORS}}, path))  # the first file wins
                except (KeyError, ValueError) as e:
                    ap.error("%s: line %d: expected a row of verify.csv (%s)" % (path, i, e))
    os.makedirs(a.out, exist_ok=True)
    runs, index = [], []
    def add(tag, h, sets):
        s = json.loads(json.dumps(tmpl))
        s["description"] = "j2 verification: %s, h %g m" % (tag, h)
        sweep.set_key(s, "particles.spacing_m", h)
        sweep.set_key(s, "time.integrator", "leapfrog")
        sweep.set_key(s, "time.cfl", a.cfl)
        for k, v in sets:
            sweep.set_key(s, k, v)
        s["output"] = {"timeseries_every_steps": 100, "snapshot_every_s": 0, "checkpoint_every_s": 10e-6, "progress_every_s": 600}
        d = os.path.join(a.out, tag, "h%g" % h)
        if run_key(tag, h) in imported and not os.path.exists(os.path.join(d, "summary.json")):
            index.append((tag, h, None))
            return
        p = sweep.write_scene(s, d)
        runs.append((p, d))
        index.append((tag, h, d))
    from reproduce import parse_variant
    series = [("leapfrog", [])] + [parse_variant(x) for x in a.series]
    series_hs = [float(x) for x in a.series_spacings.split(",") if x] or hs
    for name, sets in series:
        for h in (series_hs if sets else hs):
            add(name, h, sets)
    for v in filter(None, a.variants.split(";")):
        k, _, val = v.partition("=")
        add(k.replace(".", "_") + "_" + str(json.loads(val)), a.variant_spacing, [(k, json.loads(val))])
    results, _ = sweep.run_all(a.sph_taylor, runs, a.jobs, threads=a.threads)
    scene_of = {d: p for p, d in runs}
    # the convergence runs must finish; a variant may stop with sph-taylor's diagnostic (failure.json): that is its result
    names = [n for n, _ in series]
    rows, stopped, ok = [], [], True
    for tag, h, d in index:
        if d is None:
            rows.append(imported[run_key(tag, h)][0])
            continue
        s = results[d]
        if s is None:
            line = sweep.stopped_line(scene_of[d], d, tag, h)
            if tag not in names and line:
                stopped.append(line)
            else:
                ok = False
            continue
        est = s.get("final_face_diameter_estimators_mm", {})
        row = {"run": tag, "h_mm": h * 1e3, "particles": s["particles"], "L_mm": s["final_length_mm"],
               "end_reason": s["end_reason"], "energy_error": s["energy_error"], "wall_s": s["wall_time_s"]}
        for name, key in ESTIMATORS:
            row["R_%s_mm" % name] = 0.5 * (s["final_diameter_mm"] if key is None else est.get(key, float("nan")))
        rows.append(row)
    if not rows:
        return 1
    sweep.write_csv_atomic(rows, os.path.join(a.out, "verify.csv"),
                           "j2 Taylor bar convergence (pipelines/scripts/verify.py); lengths mm; FEM: L %g-%g, R %g-%g"
                           % (FEM_L + FEM_R))
    convs = {n: sorted([r for r in rows if r["run"] == n], key=lambda r: -r["h_mm"]) for n in names}
    conv = convs["leapfrog"]
    mid = lambda rng: 0.5 * (rng[0] + rng[1])
    rel = lambda y, rng: 0.0 if rng[0] <= y <= rng[1] else (y - (rng[0] if y < rng[0] else rng[1])) / mid(rng)
    md = ["# Verification: the j2 Taylor bar", "",
          "Leapfrog step, CFL %g. FEM (converged, quoted for this benchmark): L %g-%g mm, R %g-%g mm. "
          "err = distance outside the FEM range relative to its middle (0 inside). Goal: within 1 %% in L and 2 %% in R at "
          "the finest h; extrapolated within 0.5 %% / 1 %%." % ((a.cfl,) + FEM_L + FEM_R)]
    for name, sets in series:
        md += ["", "## %s%s" % (name, " (the scene as it is)" if not sets else ": " + "; ".join(
            "%s = %s" % (k, json.dumps(v)) for k, v in sets)), "",
               "| h mm | particles | L mm | err L | R centre | err | R caliper | err | R area | err | energy error | wall s |",
               "|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for r in convs[name]:
            md.append("| %.2f | %d | %.3f | %+.2f %% | %.3f | %+.2f %% | %.3f | %+.2f %% | %.3f | %+.2f %% | %.2g | %.0f |" % (
                r["h_mm"], r["particles"], r["L_mm"], 100 * rel(r["L_mm"], FEM_L), r["R_centre_mm"], 100 * rel(r["R_centre_mm"], FEM_R),
                r["R_caliper_mm"], 100 * rel(r["R_caliper_mm"], FEM_R), r["R_area_mm"], 100 * rel(r["R_area_mm"], FEM_R),
                r["energy_error"], r["wall_s"]))
        if len(convs[name]) >= 3:
            md += ["", "Richardson extrapolation from the three finest spacings (observed order p):", ""]
            for label, key, rng in (("L", "L_mm", FEM_L), ("R centre", "R_centre_mm", FEM_R), ("R caliper", "R_caliper_mm", FEM_R),
                                    ("R area", "R_area_mm", FEM_R)):
                p, y0 = richardson([r["h_mm"] for r in convs[name]], [r[key] for r in convs[name]])
                md.append("- %s: %s" % (label, "%s: no extrapolation" % y0 if p is None else
                                        "p = %.2f, h -> 0: %.3f mm (err %+.2f %%)" % (p, y0, 100 * rel(y0, rng))))
    taken = sorted({imported[run_key(t, h)][1] for t, h, d in index if d is None})
    if taken:
        md += ["", "Rows not run here, taken from %s: %s." % (", ".join(taken), ", ".join(
            "%s h = %g mm" % (t, h * 1e3) for t, h, d in index if d is None))]
    var = [r for r in rows if r["run"] not in names]
    if var:
        base = [r for r in conv if abs(r["h_mm"] - a.variant_spacing * 1e3) < 1e-9]
        md += ["", "One treatment changed at h = %g mm:" % (a.variant_spacing * 1e3), "",
               "| run | L mm | R centre | R caliper | R area | energy error |", "|---|---|---|---|---|---|"]
        for r in base + var:
            md.append("| %s | %.3f | %.3f | %.3f | %.3f | %.2g |" % (r["run"], r["L_mm"], r["R_centre_mm"], r["R_caliper_mm"],
                                                                 r["R_area_mm"], r["energy_error"]))
    if stopped:
        md += [""] + ["Stopped with a diagnostic (failure.json), not in the table: %s." % x for x in stopped]
    open(os.path.join(a.out, "verify.md"), "w").write("\n".join(md) + "\n")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9, 3.6))
        for sn, style in zip(names, ("o-", "s--", "^:", "d-.")):
            c = convs[sn]
            h = [r["h_mm"] for r in c]
            ax1.plot(h, [r["L_mm"] for r in c], style, label=sn)
            for name, _ in ESTIMATORS:
                ax2.plot(h, [r["R_%s_mm" % name] for r in c], style, label="%s %s" % (sn, name))
        ax1.axhspan(*FEM_L, color="gray", alpha=0.3, label="FEM")
        ax1.set_xlabel("h (mm)"); ax1.set_ylabel("final length (mm)"); ax1.legend(fontsize=7)
        ax2.axhspan(*FEM_R, color="gray", alpha=0.3, label="FEM")
        ax2.set_xlabel("h (mm)"); ax2.set_ylabel("footprint radius (mm)"); ax2.legend(fontsize=7)
        for ax in (ax1, ax2):
            ax.set_xlim(left=0); ax.grid(True, lw=0.3)
        fig.tight_layout(); fig.savefig(os.path.join(a.out, "verify.png"), dpi=120)
    except ImportError:
        pass
    print("\n".join(md))
    return 0 if ok else 1

if __name__ == "__main__":
    import cli
    sys.exit(cli.run(main))
