#!/usr/bin/python3
"""Does the j2 bar's face spread evenly round the axis? For each final.xyz given (sph-taylor's extended XYZ, SI),
the material within BAND mm of the lowest particle, in 5-degree sectors folded modulo 90 degrees (the BCC
lattice's cubic symmetry): the outermost radius per sector, and the particle count per sector for r >= R_FROM mm.
A flange locked to the lattice shows as empty sectors between full ones; an even footprint as nearly equal radii.
Usage: face_petals.py [--band 0.5] [--r-from 7] RUN/snapshots/final.xyz ..."""
import argparse
import numpy as np


def read_xyz(path):
    with open(path) as f:
        n = int(f.readline())
        f.readline()
        return np.loadtxt(f, usecols=(1, 2, 3), max_rows=n) * 1e3  # mm


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--band", type=float, default=0.5, help="mm above the lowest particle (radii)")
    ap.add_argument("--count-band", type=float, default=1.5, help="mm above the lowest particle (counts)")
    ap.add_argument("--r-from", type=float, default=7.0, help="mm: count the particles beyond this radius")
    ap.add_argument("xyz", nargs="+")
    a = ap.parse_args()
    print("| run | outermost radius per 5-degree sector (mod 90), mm | min | max | particles per sector beyond r_from | empty sectors |")
    print("|---|---|---|---|---|---|")
    for path in a.xyz:
        x, y, z = read_xyz(path).T
        r = np.hypot(x, y)
        ang = np.degrees(np.arctan2(y, x)) % 90
        sector = np.minimum((ang // 5).astype(int), 17)
        low = z < z.min() + a.band
        radii = [r[low & (sector == k)].max() if np.any(low & (sector == k)) else float("nan") for k in range(18)]
        outer = (z < z.min() + a.count_band) & (r >= a.r_from)
        counts = np.bincount(sector[outer], minlength=18)
        name = path.replace("/snapshots/final.xyz", "")
        print("| %s | %s | %.2f | %.2f | %s | %d |" % (name, " ".join("%.2f" % v for v in radii), np.nanmin(radii),
                                                    np.nanmax(radii), " ".join(str(c) for c in counts),
                                                    int(np.sum(counts == 0)) if counts.sum() else 0))


if __name__ == "__main__":
    main()
