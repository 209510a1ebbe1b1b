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
        for name in ("training", "validation"):
            if name in s:
                md.append("| %s | " % name + " | ".join("%.3f%% | %.2f%%" % (100 * s[name][q]["mean"], 100 * s[name][q]["max"]) for q in "PTK") + " |")
        md.append("")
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
    curve = os.path.join(a.run, "eos", "Cu.EOS.ANNp.curve.csv")
    if os.path.exists(curve):
        c = np.genfromtxt(curve, delimiter=",", names=True, skip_header=1)
        fig, ax = plt.subplots(figsize=(6, 4))
        for q in "PTK":
            ax.semilogy(c["wall_s"], 100 * c["train_mean_" + q], label="train mean " + q)
            ax.semilogy(c["wall_s"], 100 * c["heldout_mean_" + q], "--", label="held-out mean " + q)
        ax.set_xlabel("wall time (s)"); ax.set_ylabel("error (% of range)"); ax.legend(fontsize=7)
        fig.tight_layout(); fig.savefig(os.path.join(a.out, "learning_curve.png"), dpi=120); plt.close(fig)
        md.append("## Training error against wall time\n\n![learning curve](learning_curve.png)\n")
    with open(os.path.join(a.out, "index.md"), "w") as o:
        o.write("\n".join(md) + "\n")
    return 0

if __name__ == "__main__":
    sys.exit(main())
