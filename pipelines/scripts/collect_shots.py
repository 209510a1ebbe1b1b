#!/usr/bin/python3
"""Collects every shot's summary.json into one CSV beside Table A1's experiment and article
columns, with relative errors of final length and diameter (mm; errors dimensionless)."""
import argparse, csv, json, os, sys

def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--table", required=True)
    ap.add_argument("--shots", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    rows = [r for r in csv.DictReader(l for l in open(a.table) if not l.startswith("#"))]
    out = []
    for r in rows:
        p = os.path.join(a.shots, "v" + r["velocity_m_s"], "summary.json")
        s = json.load(open(p))
        Lf, Df = s["final_length_mm"], s["final_diameter_mm"]
        Le, De = float(r["Lf_exp_mm"]), float(r["Df_exp_mm"])
        out.append({"velocity_m_s": r["velocity_m_s"], "L0_mm": r["L0_exp_mm"],
                    "Lf_exp_mm": Le, "Lf_article_mm": r["Lf_model_mm"], "Lf_annsph_mm": round(Lf, 4),
                    "Df_exp_mm": De, "Df_article_mm": r["Df_model_mm"], "Df_annsph_mm": round(Df, 4),
                    "err_L": round((Lf - Le) / Le, 5), "err_D": round((Df - De) / De, 5),
                    "err_L_article": round((float(r["Lf_model_mm"]) - Le) / Le, 5),
                    "err_D_article": round((float(r["Df_model_mm"]) - De) / De, 5),
                    "peak_T_K": round(s["peak_temperature_K"], 1), "wall_s": round(s["wall_time_s"], 1),
                    "particles": s["particles"], "steps": s["steps"]})
    tmp = a.out + ".tmp"
    with open(tmp, "w", newline="") as f:
        f.write("# Taylor shots: experiment and article from Table A1 (Rodionov et al. 2022); lengths mm; err = (model - exp)/exp\n")
        w = csv.DictWriter(f, fieldnames=list(out[0]))
        w.writeheader()
        w.writerows(out)
    os.replace(tmp, a.out)
    mean = lambda k: sum(abs(o[k]) for o in out) / len(out)
    print("shots: mean |error| length %.2f%% diameter %.2f%% (article: %.2f%%, %.2f%%)" % (
        100 * mean("err_L"), 100 * mean("err_D"), 100 * mean("err_L_article"), 100 * mean("err_D_article")))
    return 0

if __name__ == "__main__":
    import cli
    sys.exit(cli.run(main))
