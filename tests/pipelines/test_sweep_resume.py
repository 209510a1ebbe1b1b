#!/usr/bin/env python3
"""sweep.py: a finished run counts as done whatever its output keys (they do not change the result) but not
when a physics key changed; a run stopped part-way continues from its checkpoint.h5 (--restart) when that is
newer than its scene.json, and starts afresh when the checkpoint is older (another scene's). The solver is a
stand-in script that records how it was called. Exit status 1 on a failed check."""
import json
import os
import sys
import tempfile
import time

from script_checks import check, finish, load_script

sweep = load_script("sweep")
FAKE = """#!%s
import json, os, sys
scene, out = sys.argv[sys.argv.index('--scene') + 1], sys.argv[sys.argv.index('--out') + 1]
with open(os.path.join(out, 'calls.txt'), 'a') as f:
    f.write(('restart' if '--restart' in sys.argv else 'fresh') + '\\n')
json.dump({'scene': json.load(open(scene))}, open(os.path.join(out, 'summary.json'), 'w'))
""" % sys.executable


def calls(d):
    p = os.path.join(d, "calls.txt")
    return open(p).read().split() if os.path.exists(p) else []


with tempfile.TemporaryDirectory() as d:
    fake = os.path.join(d, "fake.py")
    with open(fake, "w") as f:
        f.write(FAKE)
    os.chmod(fake, 0o755)
    scene = {"particles": {"spacing_m": 8e-4}, "output": {"timeseries_every_steps": 100, "checkpoint_every_s": 0}}
    run = os.path.join(d, "run")
    p = sweep.write_scene(scene, run)
    _, ok = sweep.run_all(fake, [(p, run)], 1, quiet=True)
    check("a new run starts afresh", ok and calls(run) == ["fresh"])

    scene["output"]["checkpoint_every_s"] = 1e-5
    p = sweep.write_scene(scene, run)
    sweep.run_all(fake, [(p, run)], 1, quiet=True)
    check("other output keys: the finished run is done", calls(run) == ["fresh"])

    scene["particles"]["spacing_m"] = 5.7e-4
    p = sweep.write_scene(scene, run)
    time.sleep(0.05)
    with open(os.path.join(run, "checkpoint.h5"), "w") as f:
        f.write("stand-in")  # written after the scene: this scene's, from a run that was stopped
    os.remove(os.path.join(run, "summary.json"))
    sweep.run_all(fake, [(p, run)], 1, quiet=True)
    check("a checkpoint newer than the scene: the run continues from it", calls(run) == ["fresh", "restart"])

    os.remove(os.path.join(run, "summary.json"))
    time.sleep(0.05)
    scene["particles"]["spacing_m"] = 4e-4
    p = sweep.write_scene(scene, run)  # the checkpoint is now another scene's
    sweep.run_all(fake, [(p, run)], 1, quiet=True)
    check("a checkpoint older than the scene: the run starts afresh", calls(run) == ["fresh", "restart", "fresh"])
finish()
