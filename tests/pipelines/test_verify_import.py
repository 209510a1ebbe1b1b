#!/usr/bin/env python3
"""verify.py --import-csv: an earlier verify.csv's rows stand in for runs of the same spacing, nothing is run for
them, the table and the Richardson extrapolation use them and say where they came from, and a file that is not a
verify.csv is refused naming its line. Lengths mm. Exit status 1 on a failed check."""
import os
import subprocess
import sys
import tempfile

from script_checks import ROOT, check, finish

VERIFY = os.path.join(ROOT, "pipelines", "scripts", "verify.py")
TEMPLATE = os.path.join(ROOT, "solver", "scenes", "j2_copper_227.json")
HEAD = "run,h_mm,particles,L_mm,end_reason,energy_error,wall_s,R_centre_mm,R_caliper_mm,R_area_mm\n"


def verify(out, csv_path, spacings):
    # /bin/false as the solver: any run it were asked for would fail the sweep
    return subprocess.run([sys.executable, VERIFY, "--template", TEMPLATE, "--sph-taylor", "/bin/false", "--out", out,
                           "--spacings", spacings, "--variants", "", "--import-csv", csv_path],
                          capture_output=True, text=True)


with tempfile.TemporaryDirectory() as d:
    src = os.path.join(d, "old.csv")
    # L = 21.4 + 0.5 h (first order), R = 7.2 - h^2 (second order): Richardson gives 21.4 and 7.2
    with open(src, "w") as f:
        f.write("# j2 Taylor bar convergence\n" + HEAD)
        for h in (0.8, 0.4, 0.2):
            f.write("leapfrog,%g,1000,%r,rod at rest,-0.005,10,%r,%r,%r\n" % (h, 21.4 + 0.5 * h, 7.2 - h * h, 7.2 - h * h,
                                                                             7.2 - h * h))
    out = os.path.join(d, "out")
    r = verify(out, src, "8e-4,4e-4,2e-4")
    check("all rows imported: nothing run, exit 0 (%s)" % r.stderr.strip()[-200:], r.returncode == 0)
    md = open(os.path.join(out, "verify.md")).read() if r.returncode == 0 else ""
    check("the table has the three spacings", all("| %.2f | 1000 |" % h in md for h in (0.8, 0.4, 0.2)))
    check("L extrapolates to 21.400 with order 1", "L: p = 1.00, h -> 0: 21.400 mm" in md)
    check("R extrapolates to 7.200 with order 2", "R centre: p = 2.00, h -> 0: 7.200 mm" in md)
    check("the file names where the rows came from", "Rows not run here, taken from %s" % src in md)
    r = verify(os.path.join(d, "out2"), src, "8e-4,4e-4,2e-4,1e-4")
    check("a spacing not in the file is run (and /bin/false fails it)", r.returncode != 0 and "FAILED" in r.stdout)
    # a variant that stops with sph-taylor's diagnostic is reported, and does not fail the study
    fake = os.path.join(d, "stops.py")
    with open(fake, "w") as f:
        f.write("#!%s\nimport json, os, sys\nscene, out = sys.argv[sys.argv.index('--scene') + 1], sys.argv[sys.argv.index('--out') + 1]\n"
                "json.dump({'step': 1240, 'detail': 'energy budget', 'scene': json.load(open(scene))}, "
                "open(os.path.join(out, 'failure.json'), 'w'))\nsys.exit(3)\n" % sys.executable)
    os.chmod(fake, 0o755)
    r = subprocess.run([sys.executable, VERIFY, "--template", TEMPLATE, "--sph-taylor", fake, "--out", os.path.join(d, "out4"),
                        "--spacings", "8e-4,4e-4,2e-4", "--variant-spacing", "4e-4", "--variants", "time.cfl=0.1",
                        "--import-csv", src], capture_output=True, text=True)
    md = open(os.path.join(d, "out4", "verify.md")).read() if os.path.exists(os.path.join(d, "out4", "verify.md")) else ""
    check("a variant stopped with a diagnostic: exit 0 and named with its step", r.returncode == 0 and
          "`time_cfl_0.1` at h = 0.4 mm stopped at step 1240: energy budget" in md)
    # a second series (--series): its rows get their own table and extrapolation
    with open(src, "a") as f:
        for h in (0.8, 0.4, 0.2):
            f.write("tl,%g,2000,%r,rod at rest,-0.01,20,%r,%r,%r\n" % (h, 21.45 + 0.2 * h * h, 7.2 - 0.3 * h, 7.2 - 0.3 * h,
                                                                       7.2 - 0.3 * h))
    r = subprocess.run([sys.executable, VERIFY, "--template", TEMPLATE, "--sph-taylor", "/bin/false", "--out",
                        os.path.join(d, "out5"), "--spacings", "8e-4,4e-4,2e-4", "--variants", "", "--import-csv", src,
                        "--series", 'tl:formulation="total_lagrangian";artificial_viscosity.alpha=0'], capture_output=True, text=True)
    md = open(os.path.join(d, "out5", "verify.md")).read() if r.returncode == 0 else ""
    check("a series is imported and exits 0 (%s)" % r.stderr.strip()[-200:], r.returncode == 0)
    check("the series has its heading with its keys",
          '## tl: formulation = "total_lagrangian"; artificial_viscosity.alpha = 0' in md)
    tl = md.split("## tl")[-1]
    check("the series' own table and extrapolation", "| 0.20 | 2000 |" in tl and "L: p = 2.00, h -> 0: 21.450 mm" in tl
          and "R centre: p = 1.00, h -> 0: 7.200 mm" in tl and "| 0.20 | 1000 |" not in tl)
    bad = os.path.join(d, "bad.csv")
    with open(bad, "w") as f:
        f.write(HEAD + "leapfrog,0.4,many,21.9,rod at rest,-0.005,10,7,7,7\n")
    r = verify(os.path.join(d, "out3"), bad, "4e-4")
    check("a malformed row is refused naming file and line", r.returncode != 0 and "bad.csv: line 2" in r.stderr
          and "Traceback" not in r.stderr)
finish()
