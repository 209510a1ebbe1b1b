#!/usr/bin/python3
"""report stage: one directory with index.md, PNG figures and CSV tables, all generated from
the run directory. Sections appear for the stages that have run."""
import argparse, json, os, subprocess, sys, datetime, platform
import h5py
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

def git_commit(root):
    try:
        return subprocess.run(["git", "-C", root, "rev-parse", "--short=12", "HEAD"], capture_output=True, text=True).stdout.strip()
    except OSError:
        return "unknown"

def thermo(a, md):
    """Thermodynamics section from eos-check's figures (eos-check/thermo.json, domain.csv, hugoniot.csv)."""
    d = os.path.join(a.run, "eos-check")
    if not os.path.exists(os.path.join(d, "thermo.json")):
        return
    t = json.load(open(os.path.join(d, "thermo.json")))
    md.append("## Thermodynamics of the EOS\n")
    md.append("Over %d states of the data's domain (every isotherm point and %d states half-way between neighbouring "
              "isotherms at the same density), analytic derivatives of the net:\n" % (t["states"], t["midpoints"]))
    g, k, h = t["grueneisen"], t["k_consistency"], t["hugoniot"]
    md.append("| figure | value | goal |\n|---|---|---|")
    md.append("| folds, dP/drho at fixed E <= 0 | %d | 0 |" % t["folds"])
    md.append("| negative heat capacity, dT/dE at fixed rho <= 0 | %d | 0 |" % t["negative_heat_capacity"])
    md.append("| Grueneisen (1/rho) dP/dE of the net vs the data's, 95th pct relative difference | %.1f%% (median %.1f%%) | 15%% |" % (
        100 * g["rel_p95"], 100 * g["rel_median"]))
    md.append("| K against rho dP/drho at fixed T, 95th pct relative difference | %.2f%% (median %.2f%%) | 3%% |" % (
        100 * k["rel_p95"], 100 * k["rel_median"]))
    if h.get("P_at_up_1km_s_Pa") is None:
        md.append("| Hugoniot | none: %s | |\n" % h.get("error", "no 300 K, P = 0 state"))
    else:
      md.append("| Hugoniot P at up = 1 km/s (from rho0 = %.0f kg/m^3, 300 K, P = 0) | %.1f GPa vs %.1f GPa measured (%+.1f%%)%s | 5%% |\n" % (
        h["rho0_kg_m3"], h["P_at_up_1km_s_Pa"] / 1e9, h["P_at_up_1km_s_experiment_Pa"] / 1e9, 100 * h["rel_diff"],
        "" if h["in_range"] else ", extrapolated beyond the training box"))
    dom = os.path.join(d, "domain.csv")
    if os.path.exists(dom):
        c = np.genfromtxt(dom, delimiter=",", names=True, skip_header=1)
        mid = c["midpoint"] > 0
        fig, axs = plt.subplots(1, 3, figsize=(13, 3.8))
        lo, hi = np.nanpercentile(c["gamma_data"][mid], [2, 98])
        for ax, col, title in ((axs[0], "gamma_data", "Grueneisen, data"), (axs[1], "gamma_net", "Grueneisen, net")):
            sc = ax.scatter(c["rho"][mid], c["E"][mid] / 1e3, c=c[col][mid], s=4, vmin=lo, vmax=hi, cmap="viridis")
            ax.set_title(title); ax.set_xlabel("density (kg/m$^3$)"); ax.set_ylabel("E (kJ/kg)")
            fig.colorbar(sc, ax=ax)
        bad = (c["dP_drho_E"] <= 0) | (c["dT_dE"] <= 0)
        krel = 100 * np.abs(c["K"] - c["K_T"]) / np.abs(c["K"])
        sc = axs[2].scatter(c["rho"], c["E"] / 1e3, c=np.minimum(krel, 10), s=3, cmap="magma_r", vmin=0, vmax=10)
        axs[2].plot(c["rho"][bad], c["E"][bad] / 1e3, "rx", ms=5, label="fold or cv <= 0 (%d)" % bad.sum())
        axs[2].set_title("|K - rho dP/drho|_T| / K (%)"); axs[2].set_xlabel("density (kg/m$^3$)"); axs[2].legend(fontsize=7)
        fig.colorbar(sc, ax=axs[2]); fig.tight_layout()
        fig.savefig(os.path.join(a.out, "thermo_maps.png"), dpi=120); plt.close(fig)
        md.append("![Grueneisen maps and K consistency](thermo_maps.png)\n")
        fig, ax = plt.subplots(figsize=(6, 3.5))
        ax.hist(np.minimum(krel, 20), bins=80)
        ax.set_xlabel("|K - rho dP/drho|_T| / K (%, clipped at 20)"); ax.set_ylabel("states")
        fig.tight_layout(); fig.savefig(os.path.join(a.out, "k_consistency.png"), dpi=120); plt.close(fig)
        md.append("![K consistency distribution](k_consistency.png)\n")
    hug = os.path.join(d, "hugoniot.csv")
    if os.path.exists(hug):
        c = np.atleast_1d(np.genfromtxt(hug, delimiter=",", names=True, skip_header=1))
        if c.size:
            fig, axs = plt.subplots(1, 2, figsize=(10, 3.8))
            axs[0].plot(c["up"] / 1e3, c["P"] / 1e9, "r-", label="ANN EOS")
            axs[0].plot(c["up"] / 1e3, c["P_exp"] / 1e9, "k--", label="Us = 3.94 + 1.489 up")
            axs[0].set_xlabel("particle velocity (km/s)"); axs[0].set_ylabel("P (GPa)"); axs[0].legend(fontsize=8)
            axs[1].plot(c["up"] / 1e3, c["Us"] / 1e3, "r-", c["up"] / 1e3, c["Us_exp"] / 1e3, "k--")
            out = c["in_range"] == 0
            axs[1].plot(c["up"][out] / 1e3, c["Us"][out] / 1e3, "rx", ms=4, label="outside the training box")
            axs[1].set_xlabel("particle velocity (km/s)"); axs[1].set_ylabel("shock velocity (km/s)"); axs[1].legend(fontsize=8)
            fig.tight_layout(); fig.savefig(os.path.join(a.out, "hugoniot.png"), dpi=120); plt.close(fig)
            md.append("![principal Hugoniot](hugoniot.png)\n")

def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--run", required=True)
    ap.add_argument("--preset", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    root = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
    md = []
    md.append("# annsph report (preset `%s`)\n" % a.preset)
    md.append("Generated %s UTC from commit `%s` on %s (%d cores).\n" % (
        datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M"), git_commit(root), platform.node(), os.cpu_count()))
    import re
    times = []
    for stage, log, pat in (("md", "md/md.log", r"wrote .*\(([0-9.]+) s\)"), ("train", "eos/train.log", r"in ([0-9.]+) s")):
        p = os.path.join(a.run, log)
        if os.path.exists(p):
            m = re.findall(pat, open(p).read())
            if m:
                times.append("%s %.0f s" % (stage, float(m[-1])))
    shots_csv = os.path.join(a.run, "shots", "results.csv")
    if os.path.exists(shots_csv):
        import csv
        rs = list(csv.DictReader(l for l in open(shots_csv) if not l.startswith("#")))
        times.append("shots %.0f s summed over %d runs" % (sum(float(r["wall_s"]) for r in rs),
                                                           sum(int(r.get("seeds", 1)) for r in rs)))
    import glob
    cal_runs = glob.glob(os.path.join(a.run, "calibration", "*", "*", "summary.json"))
    if cal_runs:
        w = [json.load(open(p)).get("wall_time_s", 0) for p in cal_runs]
        times.append("calibration %.0f s summed over %d runs" % (sum(w), len(w)))
    if times:
        times[-1] += " (shots and calibration runs are single-threaded, as many side by side as `make -j` allows)"
    if times:
        md.append("Stage run times: " + ", ".join(times) + ".\n")
    data = os.path.join(a.run, "md", "isotherms.h5")
    if os.path.exists(data):
        f = h5py.File(data, "r")
        md.append("## MD isotherms\n")
        md.append("Potential `%s`, %d atoms, strain rate %.3g 1/s; %d training pairs.\n" % (
            os.path.basename(f.attrs["potential_file"].decode() if isinstance(f.attrs["potential_file"], bytes) else f.attrs["potential_file"]),
            int(f.attrs["natoms"]), float(f.attrs["strain_rate_per_s"]), len(f["dataset/rho"])))
        fig, ax = plt.subplots(figsize=(6, 4))
        for name in sorted(f["isotherms"], key=lambda s: int(s[1:-1])):
            g = f["isotherms/" + name]
            ax.plot(g["rho"][:], g["P"][:] / 1e9, ".", ms=2, label=name[1:])
        chk = os.path.join(a.run, "eos-check", "training.csv")
        if os.path.exists(chk):
            c = np.genfromtxt(chk, delimiter=",", names=True, skip_header=1)
            ax.plot(c["rho_kg_m3"], c["P_ann"] / 1e9, "k,", label="ANN")
        ax.set_xlabel("density (kg/m$^3$)"); ax.set_ylabel("P (GPa)"); ax.legend(fontsize=6, ncol=2)
        fig.tight_layout(); fig.savefig(os.path.join(a.out, "isotherms.png"), dpi=120); plt.close(fig)
        md.append("![isotherms](isotherms.png)\n")
    summ = os.path.join(a.run, "eos-check", "summary.json")
    if os.path.exists(summ):
        s = json.load(open(summ))
        md.append("## ANN EOS errors\n")
        md.append("%s.\n" % s["definition"])
        md.append("| set | P mean | P max | T mean | T max | K mean | K max |\n|---|---|---|---|---|---|---|")
        for name in ("training", "validation", "validation_blocks"):
            if name in s:
                md.append("| %s | " % {"validation_blocks": "validation, per-block estimators (unsmoothed)"}.get(name, name) + " | ".join("%.3f%% | %.2f%%" % (100 * s[name][q]["mean"], 100 * s[name][q]["max"]) for q in "PTK") + " |")
        md.append("")
        if "table_check" in s:
            t = s["table_check"]
            md.append("Tabulated EOS `eos-check/table.h5` (%s grid, %d x %d nodes over the training box): bilinear "
                      "interpolation at %d cell centres against the net, %s: " % (
                          t["grid"], t["shape"][0], t["shape"][1], t["cells_checked"], t["definition"]) +
                      ", ".join("%s mean %.3f%% max %.2f%%" % (q, 100 * t[q]["mean"], 100 * t[q]["max"]) for q in "PTK") + ".\n")
        for name in ("training", "validation"):
            p = os.path.join(a.run, "eos-check", name + ".csv")
            if not os.path.exists(p):
                continue
            c = np.genfromtxt(p, delimiter=",", names=True, skip_header=1)
            fig, axs = plt.subplots(1, 3, figsize=(10, 3.3))
            for ax, q, sc, unit in zip(axs, "PTK", (1e9, 1, 1e9), ("GPa", "K", "GPa")):
                ax.plot(c[q + "_md"] / sc, c[q + "_ann"] / sc, ".", ms=2)
                lo, hi = np.min(c[q + "_md"]) / sc, np.max(c[q + "_md"]) / sc
                ax.plot([lo, hi], [lo, hi], "k-", lw=0.5)
                ax.set_xlabel("%s MD (%s)" % (q, unit)); ax.set_ylabel("%s ANN (%s)" % (q, unit))
            fig.suptitle("parity, %s set" % name); fig.tight_layout()
            fig.savefig(os.path.join(a.out, "parity_%s.png" % name), dpi=120); plt.close(fig)
            md.append("![parity %s](parity_%s.png)\n" % (name, name))
    thermo(a, md)
    side = os.path.join(a.run, "eos", "Cu.EOS.ANNp.json")
    rs = json.load(open(side)).get("provenance", {}).get("restarts") if os.path.exists(side) else None
    if rs and rs.get("each"):
        md.append("Restarts of the training, each checked over the data's domain (chosen by %s):\n" % rs["by"])
        md.append("| restart | held-out mean error | folds | negative cv | Grueneisen p95 | K consistency p95 | |\n|---|---|---|---|---|---|---|")
        for e in rs["each"]:
            md.append("| %d | %.3f%% | %d | %d | %.1f%% | %.2f%% | %s |" % (
                e["restart"], 100 * e["heldout_mean"], e["folds"], e["negative_cv"], 100 * e["grueneisen_rel_p95"],
                100 * e["k_consistency_rel_p95"], "chosen" if e["restart"] == rs["chosen"] else ""))
        md.append("")
    curve = os.path.join(a.run, "eos", "Cu.EOS.ANNp.curve.csv")
    if os.path.exists(curve):
        with open(curve) as f:
            comments = sum(1 for _ in iter(lambda: f.readline().startswith("#"), False))
        c = np.genfromtxt(curve, delimiter=",", names=True, skip_header=comments)
        fig, ax = plt.subplots(figsize=(6, 4))
        for q in "PTK":
            ax.semilogy(c["wall_s"], 100 * c["train_mean_" + q], label="train mean " + q)
            ax.semilogy(c["wall_s"], 100 * c["heldout_mean_" + q], "--", label="held-out mean " + q)
        ax.set_xlabel("wall time (s)"); ax.set_ylabel("error (% of range)"); ax.legend(fontsize=7)
        fig.tight_layout(); fig.savefig(os.path.join(a.out, "learning_curve.png"), dpi=120); plt.close(fig)
        md.append("## Training error against wall time\n\n![learning curve](learning_curve.png)\n")
        terms = [n for n in c.dtype.names if n.startswith("loss_")]
        if terms:
            fig, ax = plt.subplots(figsize=(6, 4))
            for n in terms:
                if np.any(c[n] > 0):
                    ax.semilogy(c["wall_s"], np.maximum(c[n], 1e-16), label=n[5:].replace("_", " "))
            ax.set_xlabel("wall time (s)"); ax.set_ylabel("loss term (normalised)"); ax.legend(fontsize=7)
            fig.tight_layout(); fig.savefig(os.path.join(a.out, "learning_curve_terms.png"), dpi=120); plt.close(fig)
            md.append("Each term of the objective:\n\n![learning curve by term](learning_curve_terms.png)\n")
    shots = os.path.join(a.run, "shots", "results.csv")
    if os.path.exists(shots):
        import csv
        rows = list(csv.DictReader(l for l in open(shots) if not l.startswith("#")))
        md.append("## Taylor shots against Table A1\n")
        states = sorted({r.get("final_length_state", "at the stop") for r in rows})
        md.append("What the experiments measured: shortening dL = L0 - Lf and radial strain eps = Df/D0 - 1; final length "
                  "and diameter beside them. err = (model - experiment) / experiment. Our final length is %s "
                  "(docs/model.md §9: the experiments' rods were measured after the test, the article's model column "
                  "at rest on the anvil).\n" % " and ".join(
                      {"unloaded": "taken unloaded, the free rod's mean length after the rebound",
                       "at the stop": "taken where the shot stopped (at rest, off the anvil or at the end time: summary.json's end_reason)"}.get(x, x) for x in states))
        seeds = sorted({int(r.get("seeds", 1)) for r in rows})
        if seeds != [1]:
            md.append("annsph: the mean over %s orientation seeds per shot, +- half their range (`SHOT_SEEDS`); the errors "
                      "are the mean's; wall time summed over the seeds.\n" % "/".join(str(k) for k in seeds))
        md.append("| v (m/s) | L0 | Lf exp | Lf article | Lf annsph | err dL | err Lf | Df exp | Df article | Df annsph | err eps "
                  "| err Df | wall (s) |")
        md.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
        def ours(r, q):  # mean, with the seeds' half range when there are several
            if int(r.get("seeds", 1)) == 1:
                return "%.2f" % float(r[q + "_annsph_mm"])
            return "%.2f +- %.3f" % (float(r[q + "_annsph_mm"]), float(r[q + "_half_range_mm"]))
        for r in rows:
            md.append("| %s | %s | %.2f | %s | %s | %+.1f%% | %+.1f%% | %.2f | %s | %s | %+.1f%% | %+.1f%% | %s |" % (
                r["velocity_m_s"], r["L0_mm"], float(r["Lf_exp_mm"]), r["Lf_article_mm"], ours(r, "Lf"),
                100 * float(r["err_dL"]), 100 * float(r["err_L"]), float(r["Df_exp_mm"]), r["Df_article_mm"],
                ours(r, "Df"), 100 * float(r["err_eps"]), 100 * float(r["err_D"]), r["wall_s"]))
        bad = [(r["velocity_m_s"], r["face_check"]) for r in rows if r.get("face_check", "-") not in ("ok", "-")]
        if bad:
            md.append("\n**Face check failed** (docs/model.md §9): the lowest plane is not a footprint, so Df is not the "
                      "footprint's diameter, in " + "; ".join("%s m/s (%s)" % b for b in bad) + ".")
        md.append("\n| mean (max) |error| | shortening | radial strain | final length | final diameter |")
        md.append("|---|---|---|---|---|")
        for label, suffix in (("annsph", ""), ("the article's model (Table A1, its L0)", "_article"),
                              ("rigid rod (no deformation)", "_rigid")):
            cell = lambda k: "%.1f%% (%.1f%%)" % (100 * np.mean([abs(float(r[k + suffix])) for r in rows]),
                                                  100 * np.max([abs(float(r[k + suffix])) for r in rows]))
            md.append("| %s | %s | %s | %s | %s |" % (label, cell("err_dL"), cell("err_eps"), cell("err_L"), cell("err_D")))
        md.append("\nA rod that does not deform scores 100 % in shortening and radial strain but only a few per cent in "
                  "final length and diameter: judge the shots by the first two columns.\n")
        v = [float(r["velocity_m_s"]) for r in rows]
        fig, axs = plt.subplots(1, 2, figsize=(10, 3.8))
        for ax, q in zip(axs, ("Lf", "Df")):
            ax.plot(v, [float(r[q + "_exp_mm"]) for r in rows], "ko", label="experiment")
            ax.plot(v, [float(r[q + "_article_mm"]) for r in rows], "bs", mfc="none", label="article model")
            ax.plot(v, [float(r[q + "_annsph_mm"]) for r in rows], "r^", label="annsph")
            ax.set_xlabel("impact velocity (m/s)"); ax.set_ylabel("final %s (mm)" % ("length" if q == "Lf" else "diameter"))
        axs[0].legend(fontsize=8); fig.tight_layout()
        fig.savefig(os.path.join(a.out, "shots.png"), dpi=120); plt.close(fig)
        md.append("![final length and diameter](shots.png)\n")
        fig, ax = plt.subplots(figsize=(6, 4))
        for r in rows:
            snap = os.path.join(a.run, "shots", r.get("first_run", "v" + r["velocity_m_s"]), "snapshots", "final.xyz")
            if not os.path.exists(snap):
                continue
            d = np.loadtxt(snap, skiprows=2, usecols=(1, 2, 3))
            rad, z = np.hypot(d[:, 0], d[:, 1]) * 1e3, d[:, 2] * 1e3
            bins = np.arange(0, z.max() + 1.0, 1.0)  # 1 mm: at least two lattice planes per bin
            idx = np.digitize(z, bins)
            prof = [(bins[i - 1], rad[idx == i].max()) for i in range(1, len(bins)) if np.any(idx == i)]
            ax.plot([p[1] for p in prof], [p[0] for p in prof], label=r["velocity_m_s"])
        ax.set_xlabel("radius of the outermost particle centre (mm)"); ax.set_ylabel("height (mm)"); ax.legend(fontsize=6, title="m/s")
        fig.tight_layout(); fig.savefig(os.path.join(a.out, "profiles.png"), dpi=120); plt.close(fig)
        md.append("![rod profiles](profiles.png)\n")
    import shutil
    cal = os.path.join(a.run, "calibration")
    if os.path.exists(os.path.join(cal, "best.json")):
        b = json.load(open(os.path.join(cal, "best.json")))
        md.append("## Calibration\n")
        md.append("Objective: %s; held out of the choice: %s m/s; spacing %g m.\n" % (
            b["objective"], ", ".join("%g" % v for v in b["held_out_velocities_m_s"]), b["spacing_m"]))
        md.append(open(os.path.join(cal, "calibration.md")).read())
        moved = ", ".join("%s %s -> %s" % (k, b["table1_values"][k], v) for k, v in b["parameters"].items())
        ho, cv, al = b["held_out_shots"], b.get("cross_validated"), b["all_shots"]
        pc = lambda st, k: "%.1f%%" % (100 * st[k]) if st and k in st else "-"
        md.append("\nChosen: %s. In shortening / radial strain: held-out shots %s / %s; cross-validated %s / %s; all nine "
                  "%s / %s (rigid rod %s / %s, the article's model %s / %s). Final length and diameter, all nine: %s / %s.\n" % (
                      moved, pc(ho, "mean_abs_err_dL"), pc(ho, "mean_abs_err_eps"), pc(cv, "mean_abs_err_dL"),
                      pc(cv, "mean_abs_err_eps"), pc(al, "mean_abs_err_dL"), pc(al, "mean_abs_err_eps"),
                      pc(b.get("rigid_rod"), "mean_abs_err_dL"), pc(b.get("rigid_rod"), "mean_abs_err_eps"),
                      pc(b.get("article_model"), "mean_abs_err_dL"), pc(b.get("article_model"), "mean_abs_err_eps"),
                      pc(al, "mean_abs_err_L"), pc(al, "mean_abs_err_D")))
        law = (b.get("power_law_fitted_to_experiments") or {}).get("cross_validated")
        if law:
            md.append("The experiments' own scatter: a power law of velocity fitted to them scores %s / %s left out, "
                      "the floor for a smooth law of velocity in shortening (not in radial strain, where a power law "
                      "is the wrong shape).\n" % (pc(law, "mean_abs_err_dL"), pc(law, "mean_abs_err_eps")))
        if os.path.exists(os.path.join(cal, "calibration.png")):
            shutil.copy(os.path.join(cal, "calibration.png"), os.path.join(a.out, "calibration.png"))
            md.append("![calibration sweep](calibration.png)\n")
    # Each study: this run's own result when its target ran here, else the one shipped in bench/results/.
    # (title, folder under the run, its file, folder under bench/results, the shipped file, target)
    studies = (
        ("Solver: error against run time", "solver-study", "study", "solver_study", "study", "solver-study"),
        ("Solver: stability suite", "stability", "suite", "stability_suite", "suite", "stability-suite"),
        ("Verification: the j2 bar against converged FEM, in h", "verify", "verify", "verify", "verify", "verify"),
        ("Verification: the j2 bar's footprint under viscosity and anvil variants", "verify", "face", "verify",
         "face_variants", "verify-face"),
        ("The article's own model reproduced (Table A1 model columns)", "reproduce", "reproduce",
         "article_reproduction", "reproduce", "reproduce"),
        ("The face diameter in h (the article's reading, 92.6 m/s)", None, None, "article_reproduction",
         "diameter_with_h", None),
        ("Model profiles and further predictions", "reproduce", "profiles", "article_reproduction", "profiles", "profiles"),
        ("Production calibration (h = 0.4 mm, seeds, leave-one-out)", "calibration-production", "calibration",
         "calibration/production", "unloaded", "calibrate-production"))
    for title, sub_run, name, shipped, shipped_name, target in studies:
        d = os.path.join(a.run, sub_run) if sub_run else None
        src = "this run (`%s/`)" % sub_run
        if d is None or not os.path.exists(os.path.join(d, name + ".md")):
            d, name = os.path.join(root, "bench", "results", shipped), shipped_name
            src = "the measurement shipped in `bench/results/%s/`%s" % (shipped, (
                " (not re-run here; `make -C pipelines %s` re-runs it)" % target) if target else "")
        if os.path.exists(os.path.join(d, name + ".md")):
            md.append("## %s\n" % title)
            md.append("From %s.\n" % src)
            text = open(os.path.join(d, name + ".md")).read()
            md.append(text)
            for png in sorted(f for f in os.listdir(d) if f.endswith(".png") and f[:-4] in (name, name + "_calibration")):
                if "(%s)" % png in text:  # a hand-annotated md places the figure itself, under its own name
                    shutil.copy(os.path.join(d, png), os.path.join(a.out, png))
                    continue
                # else named by where it comes from: the shots' own figures (profiles.png, calibration.png) keep theirs
                out_png = (sub_run if d.startswith(a.run) else shipped).replace("/", "_") + "_" + png
                shutil.copy(os.path.join(d, png), os.path.join(a.out, out_png))
                md.append("![%s](%s)\n" % (title, out_png))
    with open(os.path.join(a.out, "index.md"), "w") as o:
        o.write("\n".join(md) + "\n")
    return 0

if __name__ == "__main__":
    import cli
    sys.exit(cli.run(main))
