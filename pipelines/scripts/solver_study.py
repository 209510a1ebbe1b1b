#!/usr/bin/python3
"""Error against run time of the solver: the 92.6 m/s shot for every integrator x CFL x
particle spacing of the grid, each final length and diameter compared with a reference run
(the article's integrator, explicit Euler at CFL 0.01, h = 0.4 mm). Writes study.csv (lengths mm,
times s, errors dimensionless), study.md and study.png into --out. Runs are single-threaded,
JOBS at a time; runs already done are kept (sweep.py)."""
import argparse, csv, json, os, sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sweep

def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--template", help="scene of the 92.6 m/s shot")
    ap.add_argument("--eos")
    ap.add_argument("--sph-taylor")
    ap.add_argument("--out", required=True)
    ap.add_argument("--spacing", default="8e-4,5.7e-4,4e-4", help="particle spacings (m), comma separated")
    ap.add_argument("--cfl", default="0.01,0.03,0.1,0.2,0.3")
    ap.add_argument("--integrators", default="euler,leapfrog")
    ap.add_argument("--reference", default="euler:0.01:4e-4", help="INTEGRATOR:CFL:SPACING of the reference run")
    ap.add_argument("--reference-summary", help="summary.json of a reference run made elsewhere (then it is not run here)")
    ap.add_argument("--skip", default="", help="INTEGRATOR:CFL:SPACING runs left out (listed as not run), comma separated")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--no-run", action="store_true", help="only tabulate the runs that exist; list the others as not run")
    ap.add_argument("--from-csv", help="re-tabulate an earlier study.csv against --reference-summary (nothing is run)")
    ap.add_argument("--add-summary", action="append", default=[],
                    help="with --from-csv: INTEGRATOR:CFL:SPACING=summary.json of a run made elsewhere, added or replaced")
    a = ap.parse_args()
    if a.from_csv:
        return rebase(a)
    if not (a.template and a.eos and a.sph_taylor):
        ap.error("--template, --eos and --sph-taylor are required unless --from-csv")
    tmpl = json.load(open(a.template))
    skip = {tuple(s.split(":")) for s in a.skip.split(",") if s}
    grid = [(i, c, h) for h in a.spacing.split(",") for i in a.integrators.split(",") for c in a.cfl.split(",")]
    ref = tuple(a.reference.split(":"))
    if ref not in grid and not a.reference_summary:
        grid.append(ref)
    grid = [g for g in grid if g not in skip or g == ref]
    os.makedirs(os.path.join(a.out, "scenes"), exist_ok=True)
    runs = []
    for i, c, h in grid:
        s = json.loads(json.dumps(tmpl))
        s["description"] = "solver study: 92.6 m/s shot, %s, CFL %s, h = %s m" % (i, c, h)
        s["eos"] = {"type": "ann", "file": os.path.abspath(a.eos), "policy": "clamp"}
        sweep.set_key(s, "particles.spacing_m", float(h))
        sweep.set_key(s, "time.integrator", i)
        sweep.set_key(s, "time.cfl", float(c))
        s["output"] = {"timeseries_every_steps": 200, "checkpoint_every_s": 10e-6, "progress_every_s": 60}
        name = "%s_cfl%s_h%s" % (i, c, h)
        p = os.path.join(a.out, "scenes", name + ".json")
        if not os.path.exists(p) or json.load(open(p)) != s:
            sweep.write_json_atomic(s, p)
        runs.append((p, os.path.join(a.out, "runs", name)))
    if a.no_run:
        results = {o: (json.load(open(os.path.join(o, "summary.json"))) if os.path.exists(os.path.join(o, "summary.json")) else None)
                   for _, o in runs}
        missing = [(g, o) for g, (_, o) in zip(grid, runs) if results[o] is None and not os.path.exists(os.path.join(o, "failure.json"))]
        for g, _ in missing:
            skip.add(g)
        grid = [g for g in grid if g not in {m for m, _ in missing}]
        runs = [(s, o) for s, o in runs if o not in {o for _, o in missing}]
        ok = True
    else:
        results, ok = sweep.run_all(a.sph_taylor, runs, a.jobs)
    by = dict(zip(grid, [results[o] for _, o in runs]))
    r = json.load(open(a.reference_summary)) if a.reference_summary and os.path.exists(a.reference_summary) else by.get(ref)
    if r is None:
        print("solver-study: the reference run failed; no errors can be computed", file=sys.stderr)
        return 1
    Lr, Dr = r["final_length_mm"], r["final_diameter_mm"]
    rows = []
    for (i, c, h), s in by.items():
        row = {"integrator": i, "cfl": float(c), "spacing_mm": float(h) * 1e3}
        if s is None or s.get("end_reason", "").startswith("failed"):
            fj = os.path.join(a.out, "runs", "%s_cfl%s_h%s" % (i, c, h), "failure.json")
            why = json.load(open(fj)) if os.path.exists(fj) else {}
            row.update({"status": "stopped at step %s: %s" % (why.get("step", "?"), why.get("detail", "no summary"))})
        else:
            row = summary_row(i, c, h, s, Lr, Dr)
        rows.append(row)
    for (i, c, h) in sorted(skip):
        rows.append({"integrator": i, "cfl": float(c), "spacing_mm": float(h) * 1e3, "status": "not run"})
    write_outputs(a, rows, Lr, Dr)
    return 0 if ok else 1

def summary_row(i, c, h, s, Lr, Dr):
    return {"integrator": i, "cfl": float(c), "spacing_mm": float(h) * 1e3, "particles": s["particles"], "steps": s["steps"],
            "wall_s": round(s["wall_time_s"], 1), "threads": s.get("threads", 1) * s.get("ranks", 1),
            "L_mm": round(s["final_length_mm"], 4), "D_mm": round(s["final_diameter_mm"], 4),
            "err_L": (s["final_length_mm"] - Lr) / Lr, "err_D": (s["final_diameter_mm"] - Dr) / Dr,
            "peak_T_K": round(s["peak_temperature_K"], 1), "status": s["end_reason"]}

def rebase(a):
    """The rows of an earlier study against a new reference run (e.g. the literal article-setting run)."""
    if not a.reference_summary:
        print("solver-study: --from-csv needs --reference-summary", file=sys.stderr)
        return 2
    r = json.load(open(a.reference_summary))
    Lr, Dr = r["final_length_mm"], r["final_diameter_mm"]
    rows = []
    with open(a.from_csv) as f:
        for x in csv.DictReader(l for l in f if not l.startswith("#")):
            for k in ("cfl", "spacing_mm"):
                x[k] = float(x[k])
            if x.get("L_mm"):
                for k in ("particles", "steps", "threads"):
                    x[k] = int(float(x[k]))
                for k in ("wall_s", "L_mm", "D_mm", "peak_T_K"):
                    x[k] = float(x[k])
                x["err_L"], x["err_D"] = (x["L_mm"] - Lr) / Lr, (x["D_mm"] - Dr) / Dr
            else:
                for k in ("particles", "steps", "wall_s", "threads", "L_mm", "D_mm", "err_L", "err_D", "peak_T_K"):
                    x.pop(k, None)
            rows.append(x)
    for spec in a.add_summary:
        key, path = spec.split("=", 1)
        i, c, h = key.split(":")
        new = summary_row(i, c, h, json.load(open(path)), Lr, Dr)
        rows = [x for x in rows if (x["integrator"], x["cfl"], x["spacing_mm"]) != (new["integrator"], new["cfl"], new["spacing_mm"])]
        rows.append(new)
    os.makedirs(a.out, exist_ok=True)
    write_outputs(a, rows, Lr, Dr)
    return 0

def write_outputs(a, rows, Lr, Dr):
    rows.sort(key=lambda x: (-x["spacing_mm"], x["integrator"], x["cfl"]))
    keys = ["integrator", "cfl", "spacing_mm", "particles", "steps", "wall_s", "threads", "L_mm", "D_mm", "err_L", "err_D",
            "peak_T_K", "status"]
    tmp = os.path.join(a.out, "study.csv.tmp")
    with open(tmp, "w", newline="") as f:
        f.write("# solver error against run time, 92.6 m/s shot; reference %s (L %.4f mm, D %.4f mm); lengths mm, wall s "
                "(single-threaded runs, %d side by side), err = (run - reference)/reference\n" % (a.reference, Lr, Dr, a.jobs))
        w = csv.DictWriter(f, fieldnames=keys, restval="")
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, os.path.join(a.out, "study.csv"))
    with open(os.path.join(a.out, "study.md"), "w") as f:
        f.write("Reference: %s, L = %.3f mm, D = %.3f mm.\n\n" % (a.reference, Lr, Dr))
        f.write("| integrator | CFL | h (mm) | steps | wall (s, 1 thread) | L (mm) | D (mm) | err L | err D | outcome |\n|---|---|---|---|---|---|---|---|---|---|\n")
        for x in rows:
            if "err_L" in x:
                wall = "%.0f" % x["wall_s"] + (" (%d cores)" % x["threads"] if x.get("threads", 1) > 1 else "")
                f.write("| %s | %g | %.2f | %d | %s | %.3f | %.3f | %+.2f%% | %+.2f%% | %s |\n" % (
                    x["integrator"], x["cfl"], x["spacing_mm"], x["steps"], wall, x["L_mm"], x["D_mm"],
                    100 * x["err_L"], 100 * x["err_D"], x["status"]))
            else:
                f.write("| %s | %g | %.2f | | | | | | | %s |\n" % (x["integrator"], x["cfl"], x["spacing_mm"], x["status"]))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
        marks = {"euler": "o", "symplectic": "s", "leapfrog": "^"}
        colours = {}
        ri, rc, rh = a.reference.split(":")
        for x in rows:
            if "err_L" not in x or (x["integrator"], x["cfl"], x["spacing_mm"]) == (ri, float(rc), float(rh) * 1e3):
                continue  # the reference itself (error 0)
            col = colours.setdefault(x["spacing_mm"], "C%d" % len(colours))
            for k, q in enumerate(("err_L", "err_D")):
                ax[k].loglog(max(x["wall_s"], 0.1), max(abs(x[q]) * 100, 1e-3), marks.get(x["integrator"], "x"), color=col)
                ax[k].annotate("%g" % x["cfl"], (max(x["wall_s"], 0.1), max(abs(x[q]) * 100, 1e-3)), fontsize=6)
        for k, t in enumerate(("final length", "final diameter")):
            ax[k].set_xlabel("wall time, 1 thread (s)")
            ax[k].set_ylabel("|error| vs reference (%)")
            ax[k].set_title(t)
            ax[k].axhline(0.5, color="grey", lw=0.5)
            ax[k].grid(True, which="both", lw=0.3)
        from matplotlib.lines import Line2D
        hs = [Line2D([], [], ls="", marker=m, color="k", label=i) for i, m in marks.items() if any(r["integrator"] == i for r in rows)]
        hs += [Line2D([], [], ls="", marker="o", color=c, label="h = %.2f mm" % h) for h, c in colours.items()]
        ax[1].legend(handles=hs, fontsize=7)
        fig.suptitle("92.6 m/s shot: error against run time (labels: CFL)")
        fig.tight_layout()
        fig.savefig(os.path.join(a.out, "study.png"), dpi=120)
    except ImportError:
        print("solver-study: matplotlib missing, no plot", file=sys.stderr)
    print("solver-study: %s" % os.path.join(a.out, "study.csv"))

if __name__ == "__main__":
    import cli
    sys.exit(cli.run(main))
