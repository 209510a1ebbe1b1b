#!/usr/bin/env python3
"""calibrate.py --include (no solver runs): an earlier sweep's calibration.csv joins a new sweep's sets, a key
the earlier sweep did not sweep takes Table 1's value, and a file from another spacing or estimator, or one
that fixed an unswept key away from Table 1, is refused naming the file's line. Exit status 1 on a failed check."""
import os
import tempfile

from script_checks import check, finish, load_script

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
    r = csv_file(d, "c.csv", "A_I\n", [], [])
    e = refused(cal.included_rows, r, ["A_I"], [1], 4e-4, "caliper", rows)
    check("a file without calibrate.py's comment line is refused", e is not None and "line 1" in e)
finish()
