#!/usr/bin/python3
"""Asserts that the quick pipeline produced a complete report with physically sane shots."""
import csv, json, os, sys

run = sys.argv[1]
fail = []
for f in ("report/index.md", "report/parity_training.png", "report/shots.png", "report/profiles.png",
          "eos/Cu.EOS.ANNp", "eos/Cu.EOS.ANNp.json", "eos-check/summary.json", "shots/results.csv",
          "calibration/best.json", "calibration/calibration.csv", "report/calibration.png"):
    if not os.path.exists(os.path.join(run, f)):
        fail.append("missing " + f)
if not fail:
    rows = list(csv.DictReader(l for l in open(os.path.join(run, "shots/results.csv")) if not l.startswith("#")))
    if len(rows) != 9:
        fail.append("expected 9 shots, found %d" % len(rows))
    for r in rows:
        L0, Lf, Df = float(r["L0_mm"]), float(r["Lf_annsph_mm"]), float(r["Df_annsph_mm"])
        # shortened, widened, and within 15 % of the experiment even at CI resolution
        if not (Lf < L0 and Df > 8.0):
            fail.append("shot %s: not deformed (Lf %.2f, Df %.2f)" % (r["velocity_m_s"], Lf, Df))
        if abs(float(r["err_L"])) > 0.15 or abs(float(r["err_D"])) > 0.15:
            fail.append("shot %s: off the experiment by more than 15 %%" % r["velocity_m_s"])
        # sph-taylor's face check (docs/model.md §9): a Taylor rod's face stays a footprint
        if r.get("face_check") != "ok":
            fail.append("shot %s: face_check %r, expected 'ok'" % (r["velocity_m_s"], r.get("face_check")))
    s = json.load(open(os.path.join(run, "eos-check/summary.json")))
    if s["validation"]["P"]["mean"] > 0.02:
        fail.append("EOS validation mean error in P above 2 %")
    th = s.get("thermodynamics", {})
    if not all(isinstance(th.get(k), int) and th[k] >= 0 for k in ("folds", "negative_heat_capacity")):
        fail.append("eos-check: no fold / negative heat capacity counts in summary.json: %s" % sorted(th))
    # the trainer checked every restart over the data's domain and chose by it (train_eos.hpp)
    rs = json.load(open(os.path.join(run, "eos/Cu.EOS.ANNp.json")))["provenance"].get("restarts", {})
    each = rs.get("each", [])
    if not each or not all(e.get("folds", -1) >= 0 and e.get("negative_cv", -1) >= 0 for e in each):
        fail.append("eos-train: restarts not checked for folds and negative cv: %s" % rs)
    elif th.get("folds") is not None and [e for e in each if e["restart"] == rs.get("chosen")][0]["folds"] != th["folds"]:
        fail.append("eos-train's fold count of the chosen restart differs from eos-check's of the file")
    md = open(os.path.join(run, "report/index.md")).read()
    b = json.load(open(os.path.join(run, "calibration/best.json")))
    if b["parameters"].get("A_I") not in (2.0, 3.0, 4.0) or len(b["held_out_velocities_m_s"]) < 2:
        fail.append("calibration: unexpected choice or fewer than two held-out shots: %s" % b)
    if not b.get("cross_validated") or "rigid_rod" not in b or "article_model" not in b:
        fail.append("calibration: no cross-validated error or baselines in best.json")
    for v in [r["velocity_m_s"] for r in rows]:
        s = json.load(open(os.path.join(run, "shots", "v" + v, "summary.json")))
        est = s.get("final_face_diameter_estimators_mm", {})
        if not all(8.0 < est.get(k, 0) < 12.0 for k in ("centre_radius", "mean_caliper", "hull_area")):
            fail.append("shot %s: face diameter estimators missing or out of range: %s" % (v, est))
        if not os.path.exists(os.path.join(run, "shots", "v" + v, "profile.csv")):
            fail.append("shot %s: no profile.csv" % v)
        # the pipeline takes the final length unloaded, as the experiments did: the rod gives back its elastic strain
        if s.get("final_length_state") != "unloaded":
            fail.append("shot %s: final length not taken unloaded: %s" % (v, s.get("final_length_state")))
        else:
            t0, t1 = s["free_rod_window_s"]
            ts = list(csv.DictReader(open(os.path.join(run, "shots", "v" + v, "timeseries.csv"))))
            shortest = 1e3 * min(float(x["length_m"]) for x in ts if float(x["time_s"]) <= t0)
            free = [1e3 * float(x["length_m"]) for x in ts if t0 <= float(x["time_s"]) <= t1]
            # the mean of a free vibration lies between its extremes, above the rod's greatest compression, below L0
            if not (0 < t0 < t1 <= s["stop_time_s"]) or len(free) < 2 or not (
                    shortest < min(free) <= s["final_length_mm"] <= max(free) and s["final_length_mm"] < s["initial_length_mm"]):
                fail.append("shot %s: free-rod window %s s, unloaded length %.4f mm: not within the free rod's sampled "
                            "lengths %s, above the shortest on the anvil %.4f mm and below L0" % (
                                v, s["free_rod_window_s"], s["final_length_mm"],
                                "%.4f-%.4f" % (min(free), max(free)) if free else "(none)", shortest))
    if b.get("final_length_state") != "unloaded":
        fail.append("calibration: final length not taken unloaded: %s" % b.get("final_length_state"))
    if "| annsph | " not in md or "| rigid rod (no deformation) | " not in md:
        fail.append("report: the shots' shortening / radial strain table with its baselines is missing")
    import re
    missing = [f for f in re.findall(r"!\[[^]]*\]\(([^)]+)\)", md) if not os.path.exists(os.path.join(run, "report", f))]
    if missing:
        fail.append("report: figures referenced but not in report/: %s" % missing)
    for h in ("## ANN EOS errors", "## Thermodynamics of the EOS", "## Taylor shots against Table A1", "## MD isotherms", "## Calibration"):
        if h not in md:
            fail.append("report lacks section " + h)
print("\n".join(fail) if fail else "report complete")
print("%d passed, %d failed" % (0 if fail else 1, 1 if fail else 0))
sys.exit(1 if fail else 0)
