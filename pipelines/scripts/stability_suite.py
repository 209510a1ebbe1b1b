#!/usr/bin/python3
"""Stability suite of the solver: stiff and extreme Taylor shots, each of which must
either complete with sane results or stop with sph-taylor's diagnostic (failure.json). Sane:
rod not longer than it started (1 % allowed for the ringing of an elastic rebound), density and temperature positive and finite, energy budget closed
within /time/max_energy_error (sph-taylor stops otherwise), no particle through the anvil (ditto).
Writes suite.csv and suite.md into --out; exits 1 if a case neither completed sanely nor stopped
with a diagnostic."""
import argparse, csv, json, math, os, sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sweep

def cases():
    c = []
    for v in (20, 50, 200, 350, 500):
        c.append(("impact %d m/s" % v, {"impact_velocity_m_s": v}, "complete"))
    for r in (1e12, 1e13, 1e14):
        c.append(("mobile rho_D0 %.0e /m^2 per system" % r, {"material.dislocation.rhoD0_m2": r}, "complete"))
    c.append(("immobile rho_I0 1e15 /m^2 in total", {"material.dislocation.rhoI0_m2": 1e15,
                                                      "material.dislocation.rhoI0_per_system": False}, "complete"))
    c.append(("immobile rho_I0 1e15 /m^2 per system", {"material.dislocation.rhoI0_m2": 1e15}, "complete"))
    c.append(("500 m/s, EOS policy error (beyond the training box)", {"impact_velocity_m_s": 500, "eos.policy": "error"}, "either"))
    c.append(("500 m/s, EOS policy warn (extrapolates)", {"impact_velocity_m_s": 500, "eos.policy": "warn"}, "either"))
    c.append(("smallest step: CFL 1e-4, first 0.3 us", {"time.cfl": 1e-4, "time.end_time_s": 0.3e-6}, "complete"))
    c.append(("largest step: CFL 1.0 (leapfrog)", {"time.cfl": 1.0}, "either"))
    c.append(("explicit Euler at CFL 0.3", {"time.integrator": "euler", "time.cfl": 0.3}, "either"))
    return c

def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--template", required=True, help="base scene (a Table A1 shot)")
    ap.add_argument("--eos", required=True)
    ap.add_argument("--sph-taylor", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--spacing", type=float, default=1e-3)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    a = ap.parse_args()
    base = json.load(open(a.template))
    base["eos"] = {"type": "ann", "file": os.path.abspath(a.eos), "policy": "clamp"}
    sweep.set_key(base, "particles.spacing_m", a.spacing)
    sweep.set_key(base, "time.integrator", "leapfrog")
    sweep.set_key(base, "time.cfl", 0.3)
    base["output"] = {"timeseries_every_steps": 200, "checkpoint_every_s": 0, "progress_every_s": 600}
    runs, meta = [], []
    for k, (name, changes, expect) in enumerate(cases()):
        s = json.loads(json.dumps(base))
        s["description"] = "stability suite: " + name
        for key, v in changes.items():
            sweep.set_key(s, key, v)
        d = os.path.join(a.out, "case%02d" % k)
        os.makedirs(d, exist_ok=True)
        p = os.path.join(d, "scene.json")
        if not os.path.exists(p) or json.load(open(p)) != s:
            sweep.write_json_atomic(s, p)
            for stale in ("summary.json", "failure.json"):
                if os.path.exists(os.path.join(d, stale)):
                    os.remove(os.path.join(d, stale))
        if os.path.exists(os.path.join(d, "failure.json")) and json.load(open(os.path.join(d, "failure.json"))).get("scene") == s:
            meta.append((name, expect, d, s))
            continue  # diagnosed stop from an earlier run of the same case
        runs.append((p, d))
        meta.append((name, expect, d, s))
    sweep.run_all(a.sph_taylor, runs, a.jobs, quiet=True)
    rows, bad = [], 0
    for name, expect, d, s in meta:
        sm, fl = os.path.join(d, "summary.json"), os.path.join(d, "failure.json")
        row = {"case": name, "expected": expect}
        if os.path.exists(sm):
            r = json.load(open(sm))
            # a rod that rebounds elastically still rings axially: allow 1 % above L0
            sane = (r["final_length_mm"] < 1.01 * r["initial_length_mm"] and r["final_min_density_kg_m3"] > 0
                    and math.isfinite(r["peak_temperature_K"]) and r["peak_temperature_K"] > 0
                    and abs(r["energy_error"]) <= s["time"].get("max_energy_error", 0.1))
            if s["time"].get("end_time_s", 1) < 1e-6:
                sane = r["final_min_density_kg_m3"] > 0 and abs(r["energy_error"]) <= 0.1  # too short to shorten much
            row.update({"outcome": ("completed: " + r["end_reason"]) if sane else "INSANE RESULT", "wall_s": round(r["wall_time_s"], 1),
                        "steps": r["steps"], "energy_error": "%.2e" % r["energy_error"], "Lf_mm": round(r["final_length_mm"], 3),
                        "Df_mm": round(r["final_diameter_mm"], 3), "peak_T_K": round(r["peak_temperature_K"], 0),
                        "eos_out_of_range": r["eos_out_of_range_queries"]})
            bad += not sane
        elif os.path.exists(fl):
            f = json.load(open(fl))
            row.update({"outcome": "stopped with diagnostic at step %d: %s" % (f["step"], f["detail"]),
                        "wall_s": round(f.get("wall_time_s", 0), 1), "steps": f["step"]})
            bad += expect == "complete"
        else:
            row["outcome"] = "CRASHED (no summary.json, no failure.json): see %s/run.log" % d
            bad += 1
        rows.append(row)
    keys = ["case", "expected", "outcome", "wall_s", "steps", "energy_error", "Lf_mm", "Df_mm", "peak_T_K", "eos_out_of_range"]
    with open(os.path.join(a.out, "suite.csv"), "w", newline="") as f:
        f.write("# stability suite; spacing %g m, leapfrog CFL 0.3 unless the case says otherwise; wall s (1 thread); energy_error = budget error / initial KE\n" % a.spacing)
        w = csv.DictWriter(f, fieldnames=keys, restval="")
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(a.out, "suite.md"), "w") as f:
        f.write("| case | outcome | wall (s) | steps | energy error | Lf (mm) | Df (mm) | peak T (K) | EOS queries outside box |\n|---|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            f.write("| %s | %s | %s | %s | %s | %s | %s | %s | %s |\n" % tuple(str(r.get(k, "")) for k in
                    ("case", "outcome", "wall_s", "steps", "energy_error", "Lf_mm", "Df_mm", "peak_T_K", "eos_out_of_range")))
    print(open(os.path.join(a.out, "suite.md")).read())
    print("stability-suite: %d of %d cases unacceptable" % (bad, len(rows)))
    return 1 if bad else 0

if __name__ == "__main__":
    import cli
    sys.exit(cli.run(main))
