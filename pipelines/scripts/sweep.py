#!/usr/bin/python3
"""Runs many sph-taylor scenes side by side (a pool of JOBS single-threaded runs) and skips the
ones already done: a run counts as done when its summary.json (or failure.json, for a run that
stopped with a diagnostic) records the same scene, output keys aside (they do not change the result).
A run that was stopped part-way continues from its checkpoint.h5 when that is newer than its scene.json
(write_scene rewrites the scene only when it changes, so an older checkpoint belongs to another scene).
Used by solver_study.py and calibrate.py; a failed run is reported with its command and log and
makes the sweep fail after the others have finished (their results are kept)."""
import csv, json, os, subprocess
from concurrent.futures import ThreadPoolExecutor

def without_output(scene):
    return {k: v for k, v in scene.items() if k != "output"}

def done(scene_path, out_dir):
    """True if the run finished, or stopped with a diagnostic, for this very scene (output keys aside)."""
    for name in ("summary.json", "failure.json"):
        p = os.path.join(out_dir, name)
        try:
            if os.path.exists(p) and without_output(json.load(open(p))["scene"]) == without_output(json.load(open(scene_path))):
                return True
        except (ValueError, KeyError):
            pass
    return False

def run_all(sph_taylor, runs, jobs, threads=1, quiet=False):
    """runs: list of (scene_path, out_dir). Returns {out_dir: summary dict or None on failure}."""
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    todo = [(s, o) for s, o in runs if not done(s, o)]
    if not quiet:
        print("sweep: %d runs, %d already done, %d to run (%d at a time)" % (len(runs), len(runs) - len(todo), len(todo), jobs),
              flush=True)

    def one(so):
        s, o = so
        os.makedirs(o, exist_ok=True)
        log = os.path.join(o, "run.log")
        cmd = [sph_taylor, "--scene", s, "--out", o]
        ck = os.path.join(o, "checkpoint.h5")
        resume = os.path.exists(ck) and os.path.getmtime(ck) > os.path.getmtime(s)
        with open(log, "a" if resume else "w") as f:
            rc = subprocess.call(cmd + (["--restart"] if resume else []), stdout=f, stderr=subprocess.STDOUT, env=env)
        if rc != 0 or not os.path.exists(os.path.join(o, "summary.json")):
            tail = open(log).read().splitlines()[-3:]
            print("sweep: FAILED (exit %d): %s --scene %s --out %s; log %s\n  %s" % (rc, sph_taylor, s, o, log, "\n  ".join(tail)),
                  flush=True)
            return False
        if not quiet:
            print("sweep: done %s" % o, flush=True)
        return True

    with ThreadPoolExecutor(max_workers=max(1, jobs)) as ex:
        ok = list(ex.map(one, todo))
    results = {}
    for s, o in runs:
        p = os.path.join(o, "summary.json")
        results[o] = json.load(open(p)) if os.path.exists(p) else None
    return results, all(ok)

def stopped_line(scene_path, out_dir, name, h):
    """How the run of this very scene stopped on sph-taylor's own diagnostic (its failure.json), for a report: a
    line naming the run, its spacing h (m), step and detail; None when it has no such diagnostic."""
    if os.path.exists(os.path.join(out_dir, "summary.json")) or not done(scene_path, out_dir):
        return None
    why = json.load(open(os.path.join(out_dir, "failure.json")))
    return "`%s` at h = %g mm stopped at step %s: %s" % (name, h * 1e3, why.get("step", "?"), why.get("detail", "(no detail)"))

def set_key(scene, dotted, value):
    node = scene
    keys = dotted.split(".")
    for k in keys[:-1]:
        node = node.setdefault(k, {})
    node[keys[-1]] = value

def write_json_if_changed(obj, path):
    """path holding obj as JSON, rewritten only when it differs or is not JSON (so its mtime says when its
    content last changed, and a finished run that depends on it is kept)."""
    try:
        if json.load(open(path)) == obj:
            return
    except (FileNotFoundError, ValueError):
        pass
    write_json_atomic(obj, path)

def write_text_if_changed(text, path):
    """The same for a text file."""
    if os.path.exists(path) and open(path).read() == text:
        return
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)

def write_scene(scene, out_dir):
    """OUT_DIR/scene.json holding scene, rewritten only when it differs (so a finished run is kept);
    returns its path."""
    os.makedirs(out_dir, exist_ok=True)
    p = os.path.join(out_dir, "scene.json")
    write_json_if_changed(scene, p)
    return p

def write_csv_atomic(rows, path, comment):
    """rows (dicts with the same keys) as CSV under a '# comment' line, through a temporary file."""
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as f:
        f.write("# " + comment + "\n")
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, path)

def write_json_atomic(obj, path):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(obj, f, indent=2)
    os.replace(tmp, path)
