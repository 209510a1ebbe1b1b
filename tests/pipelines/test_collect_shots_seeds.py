#!/usr/bin/python3
"""make_scenes.py --seeds and collect_shots.py --seeds: one scene per shot and orientation seed, scenes
rewritten only when their content changes (so Make keeps finished shots), and the shot table's mean and
half range over the seeds from hand-made summaries, with the seeds whose face check failed; a run of the wrong
seed or a missing one is refused."""
import csv, json, os, subprocess, sys, tempfile

root = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
scripts = os.path.join(root, "pipelines", "scripts")
table = os.path.join(root, "pipelines", "data", "taylor_copper_table_a1.csv")
template = os.path.join(root, "solver", "scenes", "taylor_92.6_coarse.json")
fail = []

def run(script, *args):
    return subprocess.run([sys.executable, os.path.join(scripts, script), *args], capture_output=True, text=True)

def check(ok, what):
    if not ok:
        fail.append(what)

rows = [r for r in csv.DictReader(l for l in open(table) if not l.startswith("#"))]
with tempfile.TemporaryDirectory() as d:
    scenes = os.path.join(d, "scenes")
    args = ["--table", table, "--template", template, "--eos", "x.ANNp", "--out", scenes, "--spacing", "8e-4",
            "--final-state", "unloaded"]
    p = run("make_scenes.py", *args, "--seeds", "1,2")
    names = p.stdout.split()
    want = [n for r in rows for n in ("v" + r["velocity_m_s"], "v%s_seed2" % r["velocity_m_s"])]
    check(p.returncode == 0 and names == want, "make_scenes --seeds 1,2 printed %s (rc %d, %s)" % (names, p.returncode, p.stderr))
    if not fail:
        s2 = json.load(open(os.path.join(scenes, "v92.6_seed2.json")))
        s1 = json.load(open(os.path.join(scenes, "v92.6.json")))
        check(s2["orientation_seed"] == 2 and s1["orientation_seed"] == 1, "seeds in the scenes: %s, %s" % (
            s1.get("orientation_seed"), s2.get("orientation_seed")))
        check({k: v for k, v in s1.items() if k != "orientation_seed"} == {k: v for k, v in s2.items() if k != "orientation_seed"},
              "the two seeds' scenes differ in more than the seed")
        stamp = {n: os.stat(os.path.join(scenes, n + ".json")).st_mtime_ns for n in names}
        os.utime(os.path.join(scenes, "v92.6.json"), ns=(1, 1))  # a rewrite would move it
        p = run("make_scenes.py", *args, "--seeds", "1,2,3")
        check(p.returncode == 0 and len(p.stdout.split()) == 27, "make_scenes --seeds 1,2,3: %s" % p.stderr)
        check(os.stat(os.path.join(scenes, "v92.6.json")).st_mtime_ns == 1,
              "an unchanged scene was written again (Make would run its shot again)")
        check(all(os.stat(os.path.join(scenes, n + ".json")).st_mtime_ns == t for n, t in stamp.items() if n != "v92.6"),
              "unchanged scenes were written again")
        p = run("make_scenes.py", *(a if a != "unloaded" else "rest" for a in args), "--seeds", "1")
        check(json.load(open(os.path.join(scenes, "v92.6.json")))["time"]["final_state"] == "rest",
              "a changed scene was not written again")
        for bad in ("0", "1,1", "a", "1,,2"):
            p = run("make_scenes.py", *args, "--seeds", bad)
            check(p.returncode == 2 and "--seeds" in p.stderr and "positive integers" in p.stderr,
                  "--seeds %s: rc %d, %s" % (bad, p.returncode, p.stderr.strip()))

    # hand-made summaries: seed k of shot v has Lf = 30 + v / 100 + k / 1000 mm and Df = 9 + k / 100 mm
    shots = os.path.join(d, "shots")
    def summary(v, seed, seed_in_scene=None):
        return {"final_length_mm": 30 + float(v) / 100 + seed / 1000, "final_diameter_mm": 9 + seed / 100,
                "final_length_state": "unloaded", "end_reason": "free rod: one vibration period after leaving the anvil",
                "scene": {"time": {"final_state": "unloaded"}, "orientation_seed": seed if seed_in_scene is None else seed_in_scene},
                "peak_temperature_K": 400 + seed, "wall_time_s": 10.0 * seed, "particles": 8050, "steps": 1000 + seed}
    for r in rows:
        for seed in (1, 2, 3):
            name = "v" + r["velocity_m_s"] if seed == 1 else "v%s_seed%d" % (r["velocity_m_s"], seed)
            os.makedirs(os.path.join(shots, name))
            s = summary(r["velocity_m_s"], seed)
            if r["velocity_m_s"] != "37.8":  # sph-taylor's face check; 37.8 m/s has summaries from before it
                lifted = r["velocity_m_s"] == "113.6" and seed == 3
                s["face_check"] = {"ok": not lifted, "lifted": lifted, "flanged": False, "problem": ""}
            json.dump(s, open(os.path.join(shots, name, "summary.json"), "w"))
    out = os.path.join(d, "results.csv")
    p = run("collect_shots.py", "--table", table, "--shots", shots, "--out", out, "--final-state", "unloaded", "--seeds", "1,3")
    check(p.returncode == 0, "collect_shots --seeds 1,3: rc %d, %s" % (p.returncode, p.stderr))
    if p.returncode == 0:
        got = {r["velocity_m_s"]: r for r in csv.DictReader(l for l in open(out) if not l.startswith("#"))}
        for r in rows:
            g, v = got[r["velocity_m_s"]], float(r["velocity_m_s"])
            Lf, Df = 30 + v / 100 + 0.002, 9.02  # the means over seeds 1 and 3
            L0, D0 = float(r["L0_exp_mm"]), float(r["D0_exp_mm"])
            dL, eps = L0 - float(r["Lf_exp_mm"]), float(r["Df_exp_mm"]) / D0 - 1
            check(abs(float(g["Lf_annsph_mm"]) - Lf) < 1e-4 and abs(float(g["Df_annsph_mm"]) - Df) < 1e-4,
                  "shot %s: mean Lf %s Df %s, expected %.4f %.4f" % (v, g["Lf_annsph_mm"], g["Df_annsph_mm"], Lf, Df))
            check(abs(float(g["Lf_half_range_mm"]) - 0.001) < 1e-6 and abs(float(g["Df_half_range_mm"]) - 0.01) < 1e-6,
                  "shot %s: half ranges %s %s, expected 0.001 0.01" % (v, g["Lf_half_range_mm"], g["Df_half_range_mm"]))
            check(g["seeds"] == "2" and float(g["wall_s"]) == 40.0 and g["steps"] == "1003",
                  "shot %s: seeds %s, wall %s, steps %s" % (v, g["seeds"], g["wall_s"], g["steps"]))
            check(abs(float(g["err_dL"]) - ((L0 - Lf) / dL - 1)) < 1e-4 and abs(float(g["err_eps"]) - ((Df / D0 - 1) / eps - 1)) < 1e-4,
                  "shot %s: errors %s %s are not the mean's" % (v, g["err_dL"], g["err_eps"]))
        check("seeds 1,3" in open(out).readline(), "the CSV's comment does not name the seeds")
        face = {v: g["face_check"] for v, g in got.items()}
        check(face["113.6"] == "seed 3: lifted" and face["37.8"] == "-" and face["92.6"] == "ok",
              "face_check: the seed whose face lifted, '-' without the check, 'ok': %s" % face)
    # a run of another seed than its name says, and a missing seed
    bad = os.path.join(shots, "v48.5_seed2", "summary.json")
    json.dump(summary("48.5", 2, seed_in_scene=7), open(bad, "w"))
    p = run("collect_shots.py", "--table", table, "--shots", shots, "--out", out, "--final-state", "unloaded", "--seeds", "1,2")
    check(p.returncode == 1 and bad in p.stderr and "orientation_seed 7, expected 2" in p.stderr,
          "a run of the wrong seed: rc %d, %s" % (p.returncode, p.stderr.strip()))
    p = run("collect_shots.py", "--table", table, "--shots", shots, "--out", out, "--final-state", "unloaded", "--seeds", "1,4")
    check(p.returncode == 2 and "v37.8_seed4" in p.stderr and "No such file" in p.stderr and "Traceback" not in p.stderr,
          "a missing seed: rc %d, %s" % (p.returncode, p.stderr.strip()))

print("\n".join(fail) if fail else "make_scenes / collect_shots seeds: all checks passed")
sys.exit(1 if fail else 0)
