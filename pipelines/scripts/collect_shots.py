#!/usr/bin/python3
"""Collects every shot's summary.json into one CSV beside Table A1's experiment and article
columns, with relative errors in what the experiment measured, shortening dL = L0 - Lf and radial
strain eps = Df/D0 - 1, and in final length and diameter beside them (mm; errors dimensionless).
With --seeds, each shot's Lf and Df are the means over its orientation seeds (make_scenes.py names
the runs), the errors are those of the means, and the half range over the seeds stands beside them.
With --final-state, a shot whose final length was not taken in that state is an error."""
import argparse, csv, json, os, sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from calibrate import shot_errors
from make_scenes import parse_seeds, shot_name
from profiles import face_check_word

def half_range(xs):
    return (max(xs) - min(xs)) / 2

def face_check_cell(runs, seeds):
    """'ok' when every seed's face is a footprint (summary.json face_check), '-' when no summary has the check,
    otherwise the seeds whose face is not, e.g. 'seed 2: lifted'."""
    words = [face_check_word(s) for s in runs]
    if all(w == "-" for w in words):
        return "-"
    bad = ["seed %d: %s" % (k, w) for k, w in zip(seeds, words) if w != "ok"]
    return "; ".join(bad) if bad else "ok"

def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--table", required=True)
    ap.add_argument("--shots", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--final-state", choices=("rest", "unloaded"),
                    help="the state every shot's final length must be in (summary.json final_length_state)")
    ap.add_argument("--seeds", type=parse_seeds, default=[1], help="orientation seeds of every shot, e.g. 1,2,3 (default 1)")
    a = ap.parse_args()
    # summary.json says "at the stop" for a length not taken unloaded: at rest, or when the run ended otherwise
    want = {"rest": "at the stop", "unloaded": "unloaded", None: None}[a.final_state]
    rows = [r for r in csv.DictReader(l for l in open(a.table) if not l.startswith("#"))]
    out = []
    for r in rows:
        runs = []
        for seed in a.seeds:
            p = os.path.join(a.shots, shot_name(r["velocity_m_s"], seed), "summary.json")
            s = json.load(open(p))
            state = s.get("final_length_state", "at the stop")
            asked = s.get("scene", {}).get("time", {}).get("final_state", "rest")
            if want and (state != want or asked != a.final_state):
                hint = ("its scene asks for %s: write the scenes again with make_scenes.py --final-state %s" % (asked, a.final_state)
                        if asked != a.final_state else
                        "raise time/end_time_s so that the rod leaves the anvil and vibrates one period freely")
                print("collect_shots: %s: final_length_state is %r, expected %r (--final-state %s); the run ended: %s; %s" % (
                    p, state, want, a.final_state, s.get("end_reason"), hint), file=sys.stderr)
                return 1
            ran = s.get("scene", {}).get("orientation_seed", 1)
            if ran != seed:
                print("collect_shots: %s: orientation_seed %s, expected %d: write the scenes again with make_scenes.py "
                      "--seeds" % (p, ran, seed), file=sys.stderr)
                return 1
            runs.append(s)
        Lfs, Dfs = [x["final_length_mm"] for x in runs], [x["final_diameter_mm"] for x in runs]
        Lf, Df = sum(Lfs) / len(Lfs), sum(Dfs) / len(Dfs)
        Le, De = float(r["Lf_exp_mm"]), float(r["Df_exp_mm"])
        ours = shot_errors(Lf, Df, r)
        # the article's model started from its own L0 (40.2 mm, not the experiment's 40.0)
        art = shot_errors(float(r["Lf_model_mm"]), float(r["Df_model_mm"]), r, float(r["L0_model_mm"]), float(r["D0_model_mm"]))
        rigid = shot_errors(float(r["L0_exp_mm"]), float(r["D0_exp_mm"]), r)
        out.append({"velocity_m_s": r["velocity_m_s"], "L0_mm": r["L0_exp_mm"],
                    "Lf_exp_mm": Le, "Lf_article_mm": r["Lf_model_mm"], "Lf_annsph_mm": round(Lf, 4),
                    "Df_exp_mm": De, "Df_article_mm": r["Df_model_mm"], "Df_annsph_mm": round(Df, 4),
                    "seeds": len(runs), "first_run": shot_name(r["velocity_m_s"], a.seeds[0]), "Lf_half_range_mm": round(half_range(Lfs), 4),
                    "Df_half_range_mm": round(half_range(Dfs), 4), "final_length_state": state,
                    "err_dL": round(ours["err_dL"], 5), "err_eps": round(ours["err_eps"], 5),
                    "err_L": round(ours["err_L"], 5), "err_D": round(ours["err_D"], 5),
                    "err_dL_article": round(art["err_dL"], 5), "err_eps_article": round(art["err_eps"], 5),
                    "err_L_article": round(art["err_L"], 5), "err_D_article": round(art["err_D"], 5),
                    "err_dL_rigid": round(rigid["err_dL"], 5), "err_eps_rigid": round(rigid["err_eps"], 5),
                    "err_L_rigid": round(rigid["err_L"], 5), "err_D_rigid": round(rigid["err_D"], 5),
                    "peak_T_K": round(max(x["peak_temperature_K"] for x in runs), 1),
                    "wall_s": round(sum(x["wall_time_s"] for x in runs), 1),
                    "particles": runs[0]["particles"], "steps": max(x["steps"] for x in runs),
                    "face_check": face_check_cell(runs, a.seeds)})
    tmp = a.out + ".tmp"
    with open(tmp, "w", newline="") as f:
        states = sorted({o["final_length_state"] for o in out})
        f.write("# Taylor shots: experiment and article from Table A1 (Rodionov et al. 2022); lengths mm; err = (model - exp)/exp; "
                "dL = L0 - Lf, eps = Df/D0 - 1; rigid = a rod that does not deform; annsph: mean over the orientation seeds %s, "
                "half range beside it, wall_s summed over them; face_check: whether each seed's face is a footprint (summary.json, "
                "docs/model.md §9); final length taken: %s\n" % (
                    ",".join(str(k) for k in a.seeds), " and ".join(states)))
        w = csv.DictWriter(f, fieldnames=list(out[0]))
        w.writeheader()
        w.writerows(out)
    os.replace(tmp, a.out)
    mean = lambda k: sum(abs(o[k]) for o in out) / len(out)
    print("shots: mean |error| shortening %.1f%% radial strain %.1f%% (article's model %.1f%%, %.1f%%; rigid rod %.1f%%, %.1f%%); "
          "length %.2f%% diameter %.2f%%" % tuple(100 * mean(k) for k in (
              "err_dL", "err_eps", "err_dL_article", "err_eps_article", "err_dL_rigid", "err_eps_rigid", "err_L", "err_D")))
    return 0

if __name__ == "__main__":
    import cli
    sys.exit(cli.run(main))
