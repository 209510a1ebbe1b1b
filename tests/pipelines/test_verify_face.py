#!/usr/bin/env python3
"""verify_face.py: each variant's row in face.md with its profile's lowest plane and largest diameter, its flare and sph-taylor's face check, and a variant that stops with sph-taylor's own diagnostic
(failure.json) reported with its step, not failing the study; the unchanged bar failing does fail it. The solver
is a stand-in script that writes what sph-taylor writes. Exit status 1 on a failed check."""
import os
import subprocess
import sys
import tempfile

from script_checks import ROOT, check, finish

FACE = os.path.join(ROOT, "pipelines", "scripts", "verify_face.py")
TEMPLATE = os.path.join(ROOT, "solver", "scenes", "j2_copper_227.json")
# the variant named in the scene's description decides: 'stops' and the stopper stop at step 77, the broken one
# exits without a word
FAKE = """#!%s
import json, os, sys
scene, out = sys.argv[sys.argv.index('--scene') + 1], sys.argv[sys.argv.index('--out') + 1]
s = json.load(open(scene))
name = s['description'].split(': ')[1].split(',')[0]
if name in ('stops', %r):
    json.dump({'step': 77, 'detail': 'density = -1', 'scene': s}, open(os.path.join(out, 'failure.json'), 'w'))
    sys.exit(3)
if name == %r:
    sys.exit(2)
summary = {'scene': s, 'final_length_mm': 21.5, 'final_diameter_mm': 14.4, 'stop_time_s': 7e-5, 'energy_error': -0.005,
           'end_reason': 'rod at rest', 'wall_time_s': 1,
           'final_face_diameter_estimators_mm': {'centre_radius': 14.4, 'mean_caliper': 14.2, 'hull_area': 14.1}}
# sph-taylor's verdict (the unchanged bar's summary is one from before the check)
# (lifted, flanged, flared, the face over the plane D0/4 above it; None: a summary from before the flare sign)
verdict = {'bulk': (False, True, False, None), 'fine': (False, False, False, 1.19), 'both': (True, True, True, 2.31)}
if name in verdict:
    lifted, flanged, flared, flare = verdict[name]
    summary['face_check'] = {'ok': not (lifted or flanged or flared), 'lifted': lifted, 'flanged': flanged, 'problem': '...'}
    if flare is not None:
        summary['face_check'].update({'flared': flared, 'face_over_plane_above': flare})
json.dump(summary, open(os.path.join(out, 'summary.json'), 'w'))
with open(os.path.join(out, 'profile.csv'), 'w') as f:
    f.write('# final profile D(z); SI units\\nz_m,particles,diameter_centre_radius_m,diameter_mean_caliper_m,diameter_hull_area_m\\n'
            '6e-4,10,0.0221,0.0220,0.0219\\n1e-4,10,0.0144,0.0142,0.0141\\n0.02,10,0.0064,0.0064,0.0064\\n')
"""


def face(d, broken, stopper="stops"):
    fake = os.path.join(d, "fake.py")
    with open(fake, "w") as f:
        f.write(FAKE % (sys.executable, stopper, broken))
    os.chmod(fake, 0o755)
    out = os.path.join(d, "out")
    r = subprocess.run([sys.executable, FACE, "--template", TEMPLATE, "--sph-taylor", fake, "--out", out,
                        "--spacings", "8e-4", "--jobs", "1", "--variant", "bulk:artificial_viscosity.bulk_linear=0.06",
                        "--variant", "stops:velocity_gradient=\"consistent\"", "--variant", "fine:artificial_viscosity.alpha=0.9",
                        "--variant", "both:artificial_viscosity.alpha=0"], capture_output=True, text=True)
    p = os.path.join(out, "face.md")
    return r, open(p).read() if os.path.exists(p) else ""


with tempfile.TemporaryDirectory() as d:
    r, md = face(d, "none")
    check("a variant stopped with a diagnostic: exit 0 (%s)" % r.stdout.strip()[-200:], r.returncode == 0)
    check("the finished runs have their rows", "| leapfrog | - | 0.80 | 21.500 | 7.200 |" in md and "| bulk |" in md)
    check("the profile's lowest plane and largest diameter (caliper), in mm, and sph-taylor's face check",
          "| 0.10 | 22.00 | - | flange | -0.005 | rod at rest |" in md)
    check("a summary without the face check says so", "| 0.10 | 22.00 | - | - | -0.005 | rod at rest |" in md)
    rows = {l.split("|")[1].strip(): l for l in md.splitlines() if l.startswith("| ")}
    check("a face that is a footprint reads ok with its flare, one lifted, flanged and flared all three",
          "| 22.00 | 1.19 | ok |" in rows.get("fine", "") and "| 22.00 | 2.31 | lifted+flange+flared |" in rows.get("both", ""))
    check("the stopped one is named with its step and detail",
          "`stops` at h = 0.8 mm stopped at step 77: density = -1" in md and "| stops |" not in md)
with tempfile.TemporaryDirectory() as d:
    r, md = face(d, "bulk")
    check("a variant that fails without a diagnostic fails the study", r.returncode != 0 and "FAILED" in r.stdout)
with tempfile.TemporaryDirectory() as d:
    r, md = face(d, "leapfrog")
    check("the unchanged bar failing fails the study", r.returncode != 0)
with tempfile.TemporaryDirectory() as d:
    r, md = face(d, "none", stopper="leapfrog")
    check("the unchanged bar stopped on its own diagnostic fails the study, saying so",
          r.returncode != 0 and "the unchanged bar must finish: `leapfrog` at h = 0.8 mm stopped at step 77" in r.stderr)
finish()
