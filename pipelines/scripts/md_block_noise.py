#!/usr/bin/env python3
"""Block noise of md-isotherms' per-run part files (DATA.h5.parts/*_compression.h5), canonical
estimators against the raw block values, by the definition md-isotherms writes into the training set
(RMS residual of each block about a local quadratic in rho over its 21 nearest other blocks). Reads
part files, so it works while a job is still running. SI in, GPa / kJ/kg / K printed.

    md_block_noise.py DATA.h5.parts
"""
import glob
import sys

import h5py
import numpy as np


def fit_at(x, y, xq):
    s = max(np.max(np.abs(x - xq)), 1e-300)
    u = (x - xq) / s
    return np.linalg.lstsq(np.vstack([np.ones_like(u), u, u * u]).T, y, rcond=None)[0][0]


def noise(x, y, w=21):
    n = len(x)
    w = min(w, n - 1)
    ss = 0.0
    for i in range(n):
        lo = min(max(i - w // 2, 0), n - 1 - w)
        idx = [k for k in range(lo, lo + w + 1) if k != i]
        ss += (y[i] - fit_at(x[idx], y[idx], x[i])) ** 2
    return np.sqrt(ss / n)


def main():
    print("| run | blocks | P GPa canonical (raw) | E kJ/kg canonical (raw) | T K canonical (raw) | <T_kin> - T K |")
    print("|---|---|---|---|---|---|")
    for p in sorted(glob.glob(sys.argv[1] + "/*_compression.h5")):
        f = h5py.File(p, "r")
        rho = f["rho"][:]
        name = p.split("/")[-1][:-3]
        T0 = float(name[1:].split("K")[0])
        print("| %s | %d | %.4f (%.4f) | %.3f (%.3f) | %.2f (%.2f) | %+.2f |" % (
            name, len(rho), noise(rho, f["P"][:]) / 1e9, noise(rho, f["raw/P"][:]) / 1e9, noise(rho, f["E"][:]) / 1e3,
            noise(rho, f["raw/E"][:]) / 1e3, noise(rho, f["T"][:]), noise(rho, f["raw/T"][:]),
            np.mean(f["raw/T"][:]) - T0))


if __name__ == "__main__":
    import cli
    sys.exit(cli.run(main))
