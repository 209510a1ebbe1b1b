#!/usr/bin/python3
"""verify-face stage: why the j2 bar's footprint radius does not converge in h. Runs the j2 bar
(the template, leapfrog step) for each variant (the template with some keys changed: artificial
viscosity, anvil friction or standoff, ...) at each spacing, and reports per variant and h the final
length L, the footprint radius R = D/2 by each estimator of solver/measure/footprint.hpp, and where
the face's outermost particles come from (from the final snapshot, final.xyz):
  R_inner  the largest radius in the lowest layer among particles that did not start on the rod's
           outer ring (original radius below R0 - 0.75 h): the bulk of the face without its rim;
  n_rim    how many lowest-layer particles lie beyond R_inner (the rim ring);
  R_band   the largest radius within h of the lowest particle (the rim lifted off the anvil).
Writes into --out: face.csv, face.md. Resumable (sweep.py). Lengths mm."""
import argparse, json, math, os, sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sweep
from profiles import face_check_word, read_profile
from reproduce import parse_variant
from verify import FEM_L, FEM_R, ESTIMATORS


def place_rod(L, D, h):
    """The rod's initial particle centres in the solver's order (solver/sph/rod_geometry.cpp, place_rod)."""
    R = D / 2
    nz = int(math.floor(L / (h / 2) + 1e-9))
    ni = int(math.ceil(R / h)) + 1
    pts = []
    for k in range(nz):
        z, off = h / 4 + k * h / 2, (0.5 * h if k % 2 else 0.0)
        for i in range(-ni, ni + 1):
            for j in range(-ni, ni + 1):
                x, y = (i + off / h) * h, (j + off / h) * h
                if x * x + y * y <= R * R * (1 + 1e-12):
                    pts.append((x, y, z))
    return pts


def read_xyz(path):
    """Positions from an extended-XYZ snapshot (solver/io/snapshot_xyz.*): species then pos:R:3."""
    with open(path) as f:
        n = int(f.readline())
        f.readline()
        return [tuple(float(v) for v in f.readline().split()[1:4]) for _ in range(n)]


def rim(run_dir, L0, D0, h):
    """R_inner, n_rim, R_band (m) of a finished run's final snapshot; None without one."""
    p = os.path.join(run_dir, "snapshots", "final.xyz")
    if not os.path.exists(p):
        return None
    x, x0 = read_xyz(p), place_rod(L0, D0, h)
    if len(x) != len(x0):
        raise RuntimeError("%s: %d particles, the rod has %d" % (p, len(x), len(x0)))
    cx = sum(q[0] for q in x) / len(x)
    cy = sum(q[1] for q in x) / len(x)
    r = [math.hypot(q[0] - cx, q[1] - cy) for q in x]
    zmin = min(q[2] for q in x)
    low = [i for i, q in enumerate(x) if q[2] < zmin + h / 4]  # solver/measure/footprint.hpp: lowest_layer
    inner = [r[i] for i in low if math.hypot(x0[i][0], x0[i][1]) < D0 / 2 - 0.75 * h]
    r_inner = max(inner) if inner else 0.0
    n_rim = sum(1 for i in low if r[i] > r_inner)
    r_band = max(r[i] for i, q in enumerate(x) if q[2] < zmin + h)
    return r_inner, n_rim, r_band


def profile_shape(run_dir):
    """(height of the lowest lattice plane, largest plane diameter by the caliper estimator) in m from a finished
    run's profile.csv (solver/shot/profile_csv.cpp); None without one. A face that jets shows as a lowest plane
    lifted off the anvil and a plane diameter several times D0."""
    p = os.path.join(run_dir, "profile.csv")
    rows = read_profile(p) if os.path.exists(p) else []
    if not rows:
        return None
    return min(r["z_m"] for r in rows), max(r["diameter_mean_caliper_m"] for r in rows)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--template", required=True)
    ap.add_argument("--sph-taylor", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--spacings", default="8e-4,5.7e-4,4e-4", help="particle spacings (m)")
    ap.add_argument("--cfl", type=float, default=0.3)
    ap.add_argument("--variant", action="append", default=[],
                    help="NAME:KEY=JSON;KEY=JSON (the template as it is is always run, as 'leapfrog')")
    ap.add_argument("--only", action="append", default=[], help="NAME@SPACING: also run this variant at this spacing")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    a = ap.parse_args()
    tmpl = json.load(open(a.template))
    hs = [float(x) for x in a.spacings.split(",") if x]
    # the unchanged template is verify.py's convergence run, scene for scene (so its runs count as done here)
    variants = [("leapfrog", [])] + [parse_variant(v) for v in a.variant]
    extra = {}
    for o in a.only:
        n, _, h = o.partition("@")
        extra.setdefault(n, []).append(float(h))
    runs, index = [], []
    for name, sets in variants:
        for h in hs + [x for x in extra.get(name, []) if x not in hs]:
            s = json.loads(json.dumps(tmpl))
            s["description"] = "j2 verification: %s, h %g m" % (name, h)
            sweep.set_key(s, "particles.spacing_m", h)
            sweep.set_key(s, "time.integrator", "leapfrog")
            sweep.set_key(s, "time.cfl", a.cfl)
            for k, v in sets:
                sweep.set_key(s, k, v)
            s["output"] = {"timeseries_every_steps": 100, "snapshot_every_s": 0, "checkpoint_every_s": 10e-6, "progress_every_s": 600}
            d = os.path.join(a.out, name, "h%g" % h)
            runs.append((sweep.write_scene(s, d), d))
            index.append((name, sets, h))
    results, _ = sweep.run_all(a.sph_taylor, runs, a.jobs)
    L0, D0 = tmpl["rod"]["length_m"], tmpl["rod"]["diameter_m"]
    # the unchanged bar must finish; a variant may stop with sph-taylor's diagnostic (failure.json): that is its result
    rows, stopped, ok = [], [], True
    for (name, sets, h), (scene, d) in zip(index, runs):
        s = results[d]
        if s is None:
            line = sweep.stopped_line(scene, d, name, h)
            if line:
                if name == "leapfrog":
                    print("verify-face: the unchanged bar must finish: %s (%s)" % (line, d), file=sys.stderr)
                    ok = False
                else:
                    stopped.append(line)
            else:
                ok = False
            continue
        est = s.get("final_face_diameter_estimators_mm", {})
        row = {"variant": name, "keys": ";".join("%s=%s" % (k, json.dumps(v)) for k, v in sets), "h_mm": h * 1e3,
               "L_mm": s["final_length_mm"]}
        for en, key in ESTIMATORS:
            row["R_%s_mm" % en] = 0.5 * (s["final_diameter_mm"] if key is None else est.get(key, float("nan")))
        rr = rim(d, L0, D0, h)
        row["R_inner_mm"], row["n_rim"], row["R_band_mm"] = (rr[0] * 1e3, rr[1], rr[2] * 1e3) if rr else (float("nan"),) * 3
        ps = profile_shape(d)
        row["z_low_mm"], row["D_max_mm"] = (ps[0] * 1e3, ps[1] * 1e3) if ps else (float("nan"),) * 2
        row["flare"] = s.get("face_check", {}).get("face_over_plane_above")
        row["face_check"] = face_check_word(s)
        row.update({"stop_time_us": s["stop_time_s"] * 1e6, "energy_error": s["energy_error"],
                    "end_reason": s["end_reason"], "wall_s": s["wall_time_s"]})
        rows.append(row)
    if not rows:
        return 1
    sweep.write_csv_atomic(rows, os.path.join(a.out, "face.csv"),
                           "j2 face study (pipelines/scripts/verify_face.py); lengths mm; FEM: L %g-%g, R %g-%g"
                           % (FEM_L + FEM_R))
    md = ["# The j2 bar's footprint radius: variants in h", "",
          "Leapfrog step, CFL %g. FEM: L %g-%g mm, R %g-%g mm. R_inner: largest radius in the lowest layer of the "
          "particles that did not start on the rod's outer ring; n_rim: lowest-layer particles beyond it; R_band: "
          "largest radius within h of the lowest particle; z_low: height of the lowest lattice plane; D_max: the largest "
          "plane diameter (caliper) of the final profile (a face that jets: z_low lifted, D_max several D0); flare: the face's "
          "caliper over the plane's D0/4 above it (Taylor mushrooms 1.0-1.5, jetting faces 1.8-2.9); face: "
          "sph-taylor's face_check (lifted: the lowest plane more than h/8 above the lowest particle; flange: a "
          "plane 5 %% wider than the face; flared: the face 1.75 times as wide as the plane D0/4 above it)."
          % ((a.cfl,) + FEM_L + FEM_R), "",
          "| variant | keys | h mm | L mm | R centre | R caliper | R area | R_inner | n_rim | R_band | z_low | D_max | flare | face | energy error | end |",
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        md.append("| %s | %s | %.2f | %.3f | %.3f | %.3f | %.3f | %.3f | %s | %.3f | %.2f | %.2f | %s | %s | %.2g | %s |" % (
            r["variant"], r["keys"] or "-", r["h_mm"], r["L_mm"], r["R_centre_mm"], r["R_caliper_mm"], r["R_area_mm"],
            r["R_inner_mm"], r["n_rim"], r["R_band_mm"], r["z_low_mm"], r["D_max_mm"],
            "-" if r["flare"] is None else "%.2f" % r["flare"], r["face_check"], r["energy_error"], r["end_reason"]))
    if stopped:
        md += ["", "Stopped with a diagnostic (failure.json), not in the table: " + "; ".join(stopped) + "."]
    open(os.path.join(a.out, "face.md"), "w").write("\n".join(md) + "\n")
    print("\n".join(md))
    return 0 if ok else 1


if __name__ == "__main__":
    import cli
    sys.exit(cli.run(main))
