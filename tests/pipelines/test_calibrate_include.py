#!/usr/bin/env python3
"""calibrate.py --include, with a stand-in for sph-taylor: an earlier sweep's calibration.csv joins a new sweep's
sets and its runs are not run again, a key the earlier sweep did not sweep takes Table 1's value, and a file
from another spacing or estimator, or one that fixed an unswept key away from Table 1, is refused naming the
file's line. Exit status 1 on a failed check."""
import json
import os
import subprocess
import sys
import tempfile

from script_checks import ROOT, SCRIPTS, check, finish, load_script

cal = load_script("calibrate")
rows = [{"velocity_m_s": "37.8"}, {"velocity_m_s": "92.6"}]
HEAD = ("# calibration sweep at spacing 0.0004 m, diameter estimator caliper; lengths mm; err = (model - experiment)"
        "/experiment; dL = L0 - Lf, eps = Df/D0 - 1; held_out = 1: not used for the final choice\n")
COLS = "velocity_m_s,seed,held_out,Lf_mm,Df_mm,err_L,err_D,err_dL,err_eps"


def csv_file(d, name, head, keys, lines):
    p = os.path.join(d, name)
    with open(p, "w") as f:
        f.write(head + ",".join(keys + [COLS]) + "\n" + "".join(l + "\n" for l in lines))
    return p


def refused(f, *args):
    try:
        f(*args)
    except ValueError as e:
        return str(e)
    return None


with tempfile.TemporaryDirectory() as d:
    p = csv_file(d, "a.csv", HEAD, ["A_I", "rhoI0_per_system"],
                 ["3,True,37.8,1,0,39.5,8.4,0,0,0,0", "3,True,92.6,1,0,36.1,9.8,0,0,0,0",
                  "2.5,True,92.6,2,0,36.0,9.9,0,0,0,0", "3,True,50.0,1,0,38.0,9.0,0,0,0,0"])
    out = cal.included_rows(p, ["A_I", "rhoI0_per_system", "Ys0_Pa"], [1], 4e-4, "caliper", rows)
    check("seed-1 rows of the table's shots only", len(out) == 2)
    check("an unswept key takes Table 1's value (Ys0 30 MPa)", out[0][0] == (3, True, 30e6))
    check("Lf and Df as recorded", (out[1][3], out[1][4]) == (36.1, 9.8))
    check("booleans read as booleans", out[0][0][1] is True)
    e = refused(cal.included_rows, p, ["A_I"], [1], 8e-4, "caliper", rows)
    check("another spacing is refused", e is not None and "this sweep is at 0.0008 m" in e)
    e = refused(cal.included_rows, p, ["A_I"], [1], 4e-4, "centre", rows)
    check("another estimator is refused", e is not None and "caliper" in e)
    q = csv_file(d, "b.csv", HEAD, ["A_I", "rhoI0_per_system"], ["3,False,37.8,1,0,39.5,8.4,0,0,0,0"])
    e = refused(cal.included_rows, q, ["A_I"], [1], 4e-4, "caliper", rows)
    check("an unswept key away from Table 1 is refused with its line", e is not None and "line 3: rhoI0_per_system" in e)
    e = refused(cal.included_rows, p, ["A_I"], [1], 4e-4, "caliper", rows, "unloaded")
    check("a file taken at rest is refused by an unloaded sweep", e is not None and "final length rest" in e)
    u = csv_file(d, "u.csv", HEAD.replace("caliper;", "caliper; final length unloaded;"), ["A_I", "rhoI0_per_system"],
                 ["3,True,37.8,1,0,39.6,8.4,0,0,0,0"])
    check("an unloaded file joins an unloaded sweep", len(cal.included_rows(u, ["A_I"], [1], 4e-4, "caliper", rows, "unloaded")) == 1)
    e = refused(cal.included_rows, u, ["A_I"], [1], 4e-4, "caliper", rows)
    check("and is refused by one at rest", e is not None and "final length unloaded" in e)
    r = csv_file(d, "c.csv", "A_I\n", [], [])
    e = refused(cal.included_rows, r, ["A_I"], [1], 4e-4, "caliper", rows)
    check("a file without calibrate.py's comment line is refused", e is not None and "line 1" in e)

# The whole script with a stand-in for sph-taylor: the seed-1 runs the included file provides are not run again,
# the seed-2 runs are, and the choice averages both.
FAKE = """#!/usr/bin/python3
import json, os, sys
scene, out = sys.argv[sys.argv.index("--scene") + 1], sys.argv[sys.argv.index("--out") + 1]
s = json.load(open(scene))
with open(os.environ["FAKE_LOG"], "a") as f:
    f.write("%s %d\\n" % (s["impact_velocity_m_s"], s["orientation_seed"]))
json.dump({"scene": s, "final_length_mm": 38.0, "final_diameter_mm": 9.5,
           "final_face_diameter_estimators_mm": {"mean_caliper": 9.5, "hull_area": 9.5}}, open(os.path.join(out, "summary.json"), "w"))
"""
table = os.path.join(ROOT, "pipelines", "data", "taylor_copper_table_a1.csv")
shots = cal.table_rows(table)
with tempfile.TemporaryDirectory() as d:
    fake = os.path.join(d, "sph-taylor")
    open(fake, "w").write(FAKE)
    os.chmod(fake, 0o755)
    old = csv_file(d, "old.csv", HEAD, ["A_I", "rhoI0_per_system"],
                   ["3,True,%s,1,0,37.0,9.0,0,0,0,0" % r["velocity_m_s"] for r in shots])
    env = dict(os.environ, FAKE_LOG=os.path.join(d, "log"))
    p = subprocess.run([sys.executable, os.path.join(SCRIPTS, "calibrate.py"), "--table", table,
                        "--template", os.path.join(ROOT, "solver", "scenes", "taylor_92.6_coarse.json"), "--eos", "none.ANNp",
                        "--sph-taylor", fake, "--out", os.path.join(d, "out"), "--spacing", "4e-4", "--param", "A_I=3",
                        "--seeds", "1,2", "--diameter", "caliper", "--include", old, "--jobs", "1"],
                       env=env, capture_output=True, text=True)
    check("the script ran: " + p.stderr[-300:], p.returncode == 0)
    ran = open(os.path.join(d, "log")).read().split() if os.path.exists(os.path.join(d, "log")) else []
    check("only the seed-2 runs ran (%d)" % (len(ran) // 2), len(ran) == 2 * len(shots) and set(ran[1::2]) == {"2"})
    out = open(os.path.join(d, "out", "calibration.md")).read() if p.returncode == 0 else ""
    row = next((l for l in out.splitlines() if l.startswith("| %s " % shots[0]["velocity_m_s"])), "")
    check("the shot's Lf is the mean of the included and the run seed: " + row, "37.500 +- 0.500" in row)
    # unloaded: each run's scene asks for it, its folder says so, and a summary taken otherwise is an error
    p = subprocess.run([sys.executable, os.path.join(SCRIPTS, "calibrate.py"), "--table", table,
                        "--template", os.path.join(ROOT, "solver", "scenes", "taylor_92.6_coarse.json"), "--eos", "none.ANNp",
                        "--sph-taylor", fake, "--out", os.path.join(d, "out"), "--spacing", "4e-4", "--param", "A_I=3",
                        "--seeds", "1", "--diameter", "caliper", "--final-state", "unloaded", "--jobs", "1"],
                       env=env, capture_output=True, text=True)
    sc = os.path.join(d, "out", "A_I3_unloaded", "v37.8", "scene.json")
    check("an unloaded sweep's scenes ask for it, in their own folders",
          os.path.exists(sc) and json.load(open(sc))["time"]["final_state"] == "unloaded")
    check("a run whose length is not unloaded stops the choice: " + p.stderr[-200:],
          p.returncode == 1 and "its final length is not unloaded" in p.stderr)
finish()
