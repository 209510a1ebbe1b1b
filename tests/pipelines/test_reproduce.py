#!/usr/bin/env python3
"""Correctness of reproduce.py's table (no solver runs): errors against the article's model, the count of
shots within the goal, and the article-minus-centre difference with its mean and spread in mm and in units
of h. Lengths mm. Exit status 1 on a failed check."""
import os
import re
import tempfile

from script_checks import check, finish, load_script

rp = load_script("reproduce")


def row(v, seed, Lf, Dc, Da=9.0, La=36.0):
    return {"variant": "article", "velocity_m_s": v, "seed": seed, "L0_mm": 40.2, "D0_mm": 8.0,
            "Lf_article_mm": La, "Df_article_mm": Da, "Lf_mm": Lf, "Df_centre_mm": Dc,
            "Df_caliper_mm": Dc, "Df_area_mm": Dc, "end_reason": "rod at rest", "particles": 1, "wall_s": 1}


# shot 50: centre 0.2 mm below the article in both seeds (mean 8.8); shot 90: 0.1 below (8.9 +- 0.05)
table = [row("50", 1, 36.0, 8.8), row("50", 2, 36.0, 8.8), row("90", 1, 36.30, 8.85), row("90", 2, 36.30, 8.95)]
with tempfile.TemporaryDirectory() as d:
    path = os.path.join(d, "reproduce.md")
    rp.write_markdown(table, path, 0.4)
    text = open(path).read()
lines = [l for l in text.splitlines() if l.startswith("| 50 ") or l.startswith("| 90 ")]
check("one table row per shot", len(lines) == 2)
check("row 50: article - centre +0.200", lines[0].rstrip().endswith("| +0.200 |"))
check("row 90: seed mean and half range of the centre", "8.900 +- 0.050" in lines[1])
check("row 90: Lf error +0.83 %", "| +0.83 % |" in lines[1])
m = re.search(r"Article - centre over the 2 shots: mean \+0\.150 mm \(\+0\.38 h\), standard deviation 0\.071 mm, "
              r"from \+0\.100 to \+0\.200 mm", text)
check("article - centre summary: mean, h units, standard deviation, range", m is not None)
# 50: Lf exact, Df -2.2 %: outside; 90: Lf +0.83 %, Df -1.1 %: inside
check("shots within the goal", "Shots within the goal (Lf and caliper Df): 1 of 2." in text)
finish()
