#!/usr/bin/env python3
"""Hidden activation x thermodynamic terms: train each combination on one md data set, check each.

  activation_study.py --data DATA.h5 --preset trainer/presets/quick.json --bin build/bin --out DIR
                      [--iterations N] [--seconds S] [--seed N] [--restarts N] [--only leaky_relu:on,...]

For every (hidden_activation, physics on/off) it writes DIR/<act>_<on|off>/{cfg.json, Cu.EOS.ANNp,
train.log, check.json}, then DIR/study.json and DIR/study.md (the table). The preset's keys are kept
except hidden_activation, the physics weights (off: all 0; on: the trainer's defaults, or --physics)
and the iteration/time caps (the same total for every run: off runs get the physics runs' values-only
warm-up added to their iterations, so the runs differ only in what is studied).
Units: errors are fractions of each output's data range (printed in %), wall time in seconds.
"""
import argparse
import json
import os
import subprocess
import sys
import time

ACTS = ["leaky_relu", "leaky_softplus"]


def run_one(args, act, phys, outdir):
    os.makedirs(outdir, exist_ok=True)
    cfg = json.load(open(args.preset))
    cfg["description"] = f"activation study: {act}, physics {'on' if phys else 'off'} (from {os.path.basename(args.preset)})"
    cfg["hidden_activation"] = act
    if args.seed is not None:
        cfg["seed"] = args.seed
    if args.restarts is not None:
        cfg["restarts"] = args.restarts
    cfg["physics"] = dict(json.loads(args.physics)) if phys else {"k_consistency": 0, "stability": 0, "grueneisen": 0}
    # physics on: a values-only warm-up, then args.iterations with every term; off: the same total
    warm = cfg["physics"].get("warmup_iterations", 100)
    cfg["max_iterations"] = args.iterations if phys else args.iterations + warm
    cfg["max_seconds"] = args.seconds
    cfg["patience"] = args.patience
    cfg_path = os.path.join(outdir, "cfg.json")
    json.dump(cfg, open(cfg_path, "w"), indent=1)
    eos = os.path.join(outdir, "Cu.EOS.ANNp")
    t0 = time.time()
    with open(os.path.join(outdir, "train.log"), "w") as log:
        r = subprocess.run(["nice", "-n", "10", os.path.join(args.bin, "eos-train"), "--data", args.data, "--out", eos,
                            "--config", cfg_path], stdout=log, stderr=subprocess.STDOUT)
    wall = time.time() - t0
    if r.returncode:
        sys.exit(f"eos-train failed for {act}/{phys}: see {outdir}/train.log")
    check = os.path.join(outdir, "check.json")
    with open(os.path.join(outdir, "check.log"), "w") as log:
        r = subprocess.run([os.path.join(args.bin, "eos-check"), "--eos", eos, "--data", args.data, "--json", check],
                           stdout=log, stderr=subprocess.STDOUT)
    if r.returncode:
        sys.exit(f"eos-check failed for {act}/{phys}: see {outdir}/check.log")
    sc = json.load(open(eos + ".json"))
    c = json.load(open(check))
    curve = [l for l in open(eos + ".curve.csv") if l[0].isdigit()]
    return {"activation": act, "physics": phys, "seed": cfg["seed"], "wall_s": wall, "iterations": len(curve),
            "test": sc["errors"].get("test"), "test_T": sc["errors"].get("test_temperatures_K"),
            "heldout": sc["errors"]["heldout"], "train": sc["errors"]["train"],
            "folds": c["folds"], "negative_cv": c["negative_heat_capacity"], "states": c["states"],
            "gamma_p95": c["grueneisen"]["rel_p95"], "gamma_median": c["grueneisen"]["rel_median"],
            "gamma_net": [c["grueneisen"]["net_min"], c["grueneisen"]["net_max"]],
            "k_p95": c["k_consistency"]["rel_p95"], "k_median": c["k_consistency"]["rel_median"],
            "hugoniot_rel": c["hugoniot"]["rel_diff"], "hugoniot_P_GPa": c["hugoniot"]["P_at_up_1km_s_Pa"] / 1e9}


def table(rows):
    pct = lambda x: f"{100 * x:.2f}"
    out = ["| hidden | physics | test P mean / max % | test T mean / max % | test K mean / max % | folds | neg. cv | "
           "Grueneisen p95 (median) % | K consistency p95 (median) % | Hugoniot P(1 km/s) | iterations | wall s |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        e = r["test"] or r["heldout"]
        out.append(f"| {r['activation']} | {'on' if r['physics'] else 'off'} | {pct(e['P']['mean'])} / {pct(e['P']['max'])} | "
                   f"{pct(e['T']['mean'])} / {pct(e['T']['max'])} | {pct(e['K']['mean'])} / {pct(e['K']['max'])} | "
                   f"{r['folds']} | {r['negative_cv']} | {100 * r['gamma_p95']:.1f} ({100 * r['gamma_median']:.1f}) | "
                   f"{100 * r['k_p95']:.1f} ({100 * r['k_median']:.1f}) | {r['hugoniot_P_GPa']:.2f} GPa "
                   f"({100 * r['hugoniot_rel']:+.1f} %) | {r['iterations']} | {r['wall_s']:.0f} |")
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--data", required=True)
    ap.add_argument("--preset", required=True)
    ap.add_argument("--bin", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--iterations", type=int, default=300)
    ap.add_argument("--seconds", type=float, default=1800)
    ap.add_argument("--patience", type=int, default=100)
    ap.add_argument("--physics", default='{"k_consistency": 0.3, "stability": 10, "grueneisen": 0.3}')
    ap.add_argument("--seed", type=int, default=None, help="override the preset's seed")
    ap.add_argument("--restarts", type=int, default=None, help="override the preset's restarts")
    ap.add_argument("--only", default="", help="comma-separated act:on|off to run (default: all four)")
    args = ap.parse_args()
    combos = [(a, p) for a in ACTS for p in (False, True)]
    if args.only:
        want = set(args.only.split(","))
        combos = [(a, p) for a, p in combos if f"{a}:{'on' if p else 'off'}" in want]
    rows = []
    path = os.path.join(args.out, "study.json")
    if os.path.exists(path):
        rows = [r for r in json.load(open(path)) if (r["activation"], r["physics"]) not in combos]
    for a, p in combos:
        rows.append(run_one(args, a, p, os.path.join(args.out, f"{a}_{'on' if p else 'off'}")))
        rows.sort(key=lambda r: (ACTS.index(r["activation"]), r["physics"]))
        json.dump(rows, open(path, "w"), indent=1)
        open(os.path.join(args.out, "study.md"), "w").write(table(rows))
        print(table(rows), flush=True)


if __name__ == "__main__":
    main()
