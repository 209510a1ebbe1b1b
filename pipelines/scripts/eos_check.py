#!/usr/bin/python3
"""eos-check stage: evaluates the trained EOS with eos-query (batch mode) on the training and
validation isotherms of the md stage and writes parity data and error figures (SI units).
Errors are |prediction - target| / (data range of that output), as eos-train reports them."""
import argparse, csv, json, os, subprocess, sys
import h5py
import numpy as np

Q = ("rho", "E", "P", "T", "K")

def columns(f, group):
    return {q: f[group + "/" + q][:] for q in Q} if group in f else None

def block_columns(f):
    """A smoothed data set (md smoothing_points) keeps its per-block estimators: the same EOS against those,
    i.e. with the blocks' scatter in the inputs and targets (model.md §8.6). None without them."""
    isos = f["validation/isotherms"] if "validation/isotherms" in f else {}
    blocks = [isos[k] for k in isos if "block" in isos[k]]
    if not blocks:
        return None
    path = {"E": "block/E", "P": "block/P"}
    return {q: np.concatenate([g[path.get(q, q)][:] for g in blocks]) for q in Q}

def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--data", required=True)
    ap.add_argument("--eos", required=True)
    ap.add_argument("--query", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--check", help="eos-check executable: thermodynamic figures over the data's domain")
    a = ap.parse_args()
    f = h5py.File(a.data, "r")
    summary = {"definition": "|prediction - target| / (training data range of the output)"}
    ranges = {q: np.ptp(f["dataset/" + q][:]) for q in ("P", "T", "K")}
    for name, cols in (("training", columns(f, "dataset")), ("validation", columns(f, "validation/dataset")),
                       ("validation_blocks", block_columns(f))):
        if cols is None:
            continue
        rho, E = cols["rho"], cols["E"]
        pts = os.path.join(a.out, name + "_points.csv")
        res = os.path.join(a.out, name + "_eos.csv")
        with open(pts, "w") as o:
            o.write("rho_kg_m3,E_J_kg\n")
            for r, e in zip(rho, E):
                o.write(f"{r:.17g},{e:.17g}\n")
        subprocess.run([a.query, "--eos", a.eos, "--in", pts, "--out", res, "--policy", "warn"], check=True)
        pred = np.genfromtxt(res, delimiter=",", names=True)
        rows = {"rho_kg_m3": rho, "E_J_kg": E}
        errs = {}
        for q, col in (("P", "P_Pa"), ("T", "T_K"), ("K", "K_Pa")):
            t = cols[q]
            rows[q + "_md"] = t
            rows[q + "_ann"] = pred[col]
            d = np.abs(pred[col] - t) / ranges[q]
            errs[q] = {"mean": float(d.mean()), "max": float(d.max())}
        summary[name] = errs
        with open(os.path.join(a.out, name + ".csv"), "w", newline="") as o:
            w = csv.writer(o)
            w.writerow(["# parity data, SI units (kg/m^3, J/kg, Pa, K)"])
            w.writerow(list(rows))
            for i in range(len(rho)):
                w.writerow([f"{rows[k][i]:.10g}" for k in rows])
    # a 64 x 64 grid over the training box (from the sidecar when present), for maps of P, T, K
    box = json.load(open(a.eos + ".json"))["training_ranges"] if os.path.exists(a.eos + ".json") else None
    if box:
        pts = os.path.join(a.out, "grid_points.csv")
        with open(pts, "w") as o:
            o.write("rho_kg_m3,E_J_kg\n")
            for r in np.linspace(box["rho"][0], box["rho"][1], 64):
                for e in np.linspace(box["E"][0], box["E"][1], 64):
                    o.write(f"{r:.17g},{e:.17g}\n")
        subprocess.run([a.query, "--eos", a.eos, "--in", pts, "--out", os.path.join(a.out, "grid.csv"), "--policy", "warn"],
                       check=True)
    # the EOS as a table (for codes that read tabular EOS) and the error of its bilinear interpolation
    table = os.path.join(a.out, "table.h5")
    r = subprocess.run([a.query, "--eos", a.eos, "--table", table, "--shape", "65x65", "--check-table", table,
                        "--policy", "warn"], check=True, capture_output=True, text=True)
    summary["table_check"] = json.loads(r.stdout)
    if a.check:
        # folds, heat capacity, Grueneisen, K consistency and the Hugoniot (eos-check prints them too)
        subprocess.run([a.check, "--eos", a.eos, "--data", a.data, "--json", os.path.join(a.out, "thermo.json"),
                        "--csv-dir", a.out], check=True)
        summary["thermodynamics"] = json.load(open(os.path.join(a.out, "thermo.json")))
    with open(os.path.join(a.out, "summary.json"), "w") as o:
        json.dump(summary, o, indent=2)
    for name in ("training", "validation", "validation_blocks"):
        if name in summary:
            print("eos-check: %-17s " % name + "  ".join(
                "%s %.3f%% / %.2f%%" % (q, 100 * summary[name][q]["mean"], 100 * summary[name][q]["max"]) for q in "PTK"))
    return 0

if __name__ == "__main__":
    import cli
    sys.exit(cli.run(main))
