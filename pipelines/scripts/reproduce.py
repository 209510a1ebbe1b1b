#!/usr/bin/python3
"""reproduce stage: the article's own model column of Table A1, shot by shot, with our solver.
For each reading (a variant: the template with some keys changed), each Table A1 shot (the
article's L0 and D0) and each orientation seed, one run; the table compares final length,
face diameter (every estimator of solver/measure/footprint.hpp), shortening dL = L0 - Lf and
radial strain eps = Df/D0 - 1 with the article's model, as mean and spread over the seeds.
Writes into --out: reproduce.csv (one row per run) and reproduce.md. Resumable: finished runs
are skipped. Lengths mm, errors (ours - article)/article."""
import argparse, csv, json, os, statistics, sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sweep
from make_scenes import table_rows

GOAL_L, GOAL_D = 0.01, 0.02  # issue goal: every shot within 1 % in Lf and 2 % in Df of the article's model

def parse_variant(text):
    """NAME:KEY=JSON;KEY=JSON -> (name, [(key, value)])"""
    name, _, rest = text.partition(":")
    sets = []
    for kv in filter(None, rest.split(";")):
        k, eq, v = kv.partition("=")
        if not eq:
            raise ValueError("--variant %s: expected KEY=JSON after the name" % text)
        sets.append((k.strip(), json.loads(v)))
    return name, sets

def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--table", required=True)
    ap.add_argument("--template", required=True)
    ap.add_argument("--eos", required=True)
    ap.add_argument("--sph-taylor", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--seeds", default="1,2,3")
    ap.add_argument("--spacing", type=float, help="particle spacing (m); default the template's")
    ap.add_argument("--shots", default="", help="impact velocities to run (default all)")
    ap.add_argument("--variant", action="append", default=[],
                    help="NAME:KEY=JSON;KEY=JSON, e.g. per_system:material.dislocation.rhoI0_per_system=true "
                         "(default: one variant, the template as it is)")
    ap.add_argument("--import-csv", dest="import_csv", action="append", default=[],
                    help="an earlier reproduce.csv: its rows stand in for runs of the same variant, shot and seed "
                         "that have no summary here (they are counted as done and not run; the caller vouches "
                         "that they ran the same scene)")
    ap.add_argument("--no-run", dest="no_run", action="store_true",
                    help="run nothing: tabulate the runs that are finished (and the imported rows)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    a = ap.parse_args()
    imported = {}
    for path in a.import_csv:
        with open(path) as f:
            for t in csv.DictReader(l for l in f if not l.startswith("#")):
                imported[(t["variant"], t["velocity_m_s"], int(t["seed"]))] = t
    variants = [parse_variant(v) for v in a.variant] or [("article", [])]
    seeds = [int(s) for s in a.seeds.split(",") if s]
    rows = table_rows(a.table)
    if a.shots:
        want = {float(v) for v in a.shots.split(",")}
        rows = [r for r in rows if float(r["velocity_m_s"]) in want]
    tmpl = json.load(open(a.template))
    tmpl["eos"]["file"] = os.path.abspath(a.eos)
    runs, index = [], []
    for vname, sets in variants:
        for r in rows:
            for seed in seeds:
                s = json.loads(json.dumps(tmpl))
                s["description"] = "article reproduction, %s: Table A1 shot at %s m/s, seed %d" % (vname, r["velocity_m_s"], seed)
                s["impact_velocity_m_s"] = float(r["velocity_m_s"])
                s["rod"] = {"length_m": float(r["L0_model_mm"]) / 1e3, "diameter_m": float(r["D0_model_mm"]) / 1e3}
                s["orientation_seed"] = seed
                if a.spacing:
                    sweep.set_key(s, "particles.spacing_m", a.spacing)
                for k, v in sets:
                    sweep.set_key(s, k, v)
                s.setdefault("output", {})["progress_every_s"] = 600
                d = os.path.join(a.out, vname, "v" + r["velocity_m_s"], "seed%d" % seed)
                if (vname, r["velocity_m_s"], seed) in imported and not os.path.exists(os.path.join(d, "summary.json")):
                    index.append((vname, r, seed))
                    runs.append((None, d))
                    continue
                p = sweep.write_scene(s, d)
                runs.append((p, d))
                index.append((vname, r, seed))
    if a.no_run:
        results, ok = {d: (json.load(open(os.path.join(d, "summary.json"))) if sweep.done(p, d) and
                           os.path.exists(os.path.join(d, "summary.json")) else None) for p, d in runs if p}, True
    else:
        results, ok = sweep.run_all(a.sph_taylor, [(p, d) for p, d in runs if p], a.jobs)
    table = []
    for (p, d), (vname, r, seed) in zip(runs, index):
        if p is None:  # an imported row
            t = imported[(vname, r["velocity_m_s"], seed)]
            table.append({"variant": vname, "velocity_m_s": r["velocity_m_s"], "seed": seed,
                          "L0_mm": float(r["L0_model_mm"]), "D0_mm": float(r["D0_model_mm"]),
                          "Lf_article_mm": float(r["Lf_model_mm"]), "Df_article_mm": float(r["Df_model_mm"]),
                          "Lf_mm": float(t["Lf_mm"]), "Df_centre_mm": float(t["Df_centre_mm"]),
                          "Df_caliper_mm": float(t["Df_caliper_mm"]), "Df_area_mm": float(t["Df_area_mm"]),
                          "end_reason": t["end_reason"], "particles": t.get("particles", ""), "wall_s": t.get("wall_s", "")})
            continue
        s = results[d]
        if s is None:
            continue
        est = s.get("final_face_diameter_estimators_mm", {})
        table.append({"variant": vname, "velocity_m_s": r["velocity_m_s"], "seed": seed,
                      "L0_mm": float(r["L0_model_mm"]), "D0_mm": float(r["D0_model_mm"]),
                      "Lf_article_mm": float(r["Lf_model_mm"]), "Df_article_mm": float(r["Df_model_mm"]),
                      "Lf_mm": s["final_length_mm"], "Df_centre_mm": s["final_diameter_mm"],
                      "Df_caliper_mm": est.get("mean_caliper", float("nan")), "Df_area_mm": est.get("hull_area", float("nan")),
                      "end_reason": s["end_reason"], "particles": s["particles"], "wall_s": s["wall_time_s"]})
    if not table:
        print("reproduce: no finished runs", file=sys.stderr)
        return 1
    os.makedirs(a.out, exist_ok=True)
    sweep.write_csv_atomic(table, os.path.join(a.out, "reproduce.csv"),
                           "article reproduction runs (pipelines/scripts/reproduce.py); lengths mm; article = Table A1 model columns")
    spacing = a.spacing or tmpl["particles"]["spacing_m"]
    write_markdown(table, os.path.join(a.out, "reproduce.md"), spacing * 1e3)
    print(open(os.path.join(a.out, "reproduce.md")).read())
    return 0 if ok else 1

def mean_spread(xs):
    return statistics.fmean(xs), (max(xs) - min(xs)) / 2 if len(xs) > 1 else 0.0

def write_markdown(table, path, h_mm):
    out = ["# Article reproduction", "",
           "Our solver against the article's own model (Table A1 'model' columns, its L0 and D0). Mean over "
           "orientation seeds, +- half the range. err = (ours - article)/article; dL = L0 - Lf, eps = Df/D0 - 1. "
           "Goal: every shot within %g %% in Lf and %g %% in Df. Particle spacing h = %.3g mm; 'article - centre' is the "
           "article's Df less our centre estimator's, in mm: a difference that stays the same from shot to shot is a "
           "matter of how the diameter is measured, one that grows with v a matter of the material's response." % (
               100 * GOAL_L, 100 * GOAL_D, h_mm), ""]
    for vname in dict.fromkeys(t["variant"] for t in table):
        rows = [t for t in table if t["variant"] == vname]
        out += ["## %s" % vname, "",
                "| v m/s | seeds | Lf article | Lf ours | err Lf | dL err | Df article | Df centre | err | Df caliper | err | Df area | err | eps err (caliper) | article - centre |",
                "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
        gaps = []
        within, n, errs = 0, 0, {"L": [], "dL": [], "c": [], "k": [], "a": [], "eps": []}
        spread = {"L": 0.0, "c": 0.0, "k": 0.0, "a": 0.0}  # largest half range over the seeds
        for v in dict.fromkeys(t["velocity_m_s"] for t in rows):
            g = [t for t in rows if t["velocity_m_s"] == v]
            L0, D0, La, Da = g[0]["L0_mm"], g[0]["D0_mm"], g[0]["Lf_article_mm"], g[0]["Df_article_mm"]
            L, Ls = mean_spread([t["Lf_mm"] for t in g])
            c, cs = mean_spread([t["Df_centre_mm"] for t in g])
            k, ks = mean_spread([t["Df_caliper_mm"] for t in g])
            ar, ars = mean_spread([t["Df_area_mm"] for t in g])
            e = {"L": (L - La) / La, "dL": ((L0 - L) - (L0 - La)) / (L0 - La), "c": (c - Da) / Da, "k": (k - Da) / Da,
                 "a": (ar - Da) / Da, "eps": ((k / D0 - 1) - (Da / D0 - 1)) / (Da / D0 - 1)}
            for key in errs:
                errs[key].append(abs(e[key]))
            for key, x in (("L", Ls), ("c", cs), ("k", ks), ("a", ars)):
                spread[key] = max(spread[key], x)
            gaps.append(Da - c)
            n += 1
            within += abs(e["L"]) <= GOAL_L and abs(e["k"]) <= GOAL_D
            out.append("| %s | %d | %.3f | %.3f +- %.3f | %+.2f %% | %+.1f %% | %.3f | %.3f +- %.3f | %+.2f %% | %.3f +- %.3f | %+.2f %% | %.3f +- %.3f | %+.2f %% | %+.1f %% | %+.3f |" % (
                v, len(g), La, L, Ls, 100 * e["L"], 100 * e["dL"], Da, c, cs, 100 * e["c"], k, ks, 100 * e["k"], ar, ars,
                100 * e["a"], 100 * e["eps"], Da - c))
        m = {k: 100 * statistics.fmean(v) for k, v in errs.items()}
        out += ["", "Mean |err|: Lf %.2f %%, shortening %.1f %%, Df centre %.2f %%, caliper %.2f %%, area %.2f %%, radial strain (caliper) %.1f %%. "
                "Shots within the goal (Lf and caliper Df): %d of %d. Largest seed half range: Lf %.3f mm, Df centre %.3f, "
                "caliper %.3f, area %.3f mm." % (m["L"], m["dL"], m["c"], m["k"], m["a"], m["eps"], within, n, spread["L"],
                                                spread["c"], spread["k"], spread["a"]),
                "", "Article - centre over the %d shots: mean %+.3f mm (%+.2f h), standard deviation %.3f mm, from %+.3f to %+.3f mm." % (
                    len(gaps), statistics.fmean(gaps), statistics.fmean(gaps) / h_mm,
                    statistics.stdev(gaps) if len(gaps) > 1 else 0.0, min(gaps), max(gaps)), ""]
    tmp = path + ".tmp"
    open(tmp, "w").write("\n".join(out) + "\n")
    os.replace(tmp, path)

if __name__ == "__main__":
    import cli
    sys.exit(cli.run(main))
