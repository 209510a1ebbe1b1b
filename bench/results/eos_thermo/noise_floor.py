#!/usr/bin/env python3
"""The test temperature error's noise floor, and whether longer MD blocks lower it.

    noise_floor.py EOS.ANNp DATA.h5

1. Per validation isotherm: the block energy's scatter sigma_E (the md stage's noise_E_J_per_kg attribute:
   RMS residual about a local quadratic in rho over the 21 nearest other blocks), the net's heat capacity
   c_v = 1 / (dT/dE)_rho, and sigma_E / c_v: the temperature error an exact EOS would show at the noisy
   input E. Then the net's T error at the raw test inputs against its error at smoothed inputs (E replaced
   by the local quadratic through the 21 nearest blocks and the block itself).
2. Merging k consecutive 50-step blocks of each compression branch (non-overlapping; the window kept at
   the same density width, max(21/k, 8) merged blocks): sigma_E and sigma_P for k = 1, 2, 4, 8.
3. Autocorrelation of the residuals about a wide smooth (local quadratic over 61 blocks) at lags of
   1, 2, 4, 8, 16 blocks.
Units: errors in % of the output's data range; sigma_E kJ/kg, sigma_P MPa, c_v J/(kg K).
"""
import sys

import h5py
import numpy as np


def read_annp(path):
    L = [l.rstrip('\n') for l in open(path)]
    nl = int(L[0]); sizes = [int(x) for x in L[1].split()]
    i = 3; W = []
    for j in range(1, nl):
        W.append(np.array([[float(x) for x in L[i + k].split()] for k in range(sizes[j])])); i += sizes[j]
        while i < len(L) and L[i].strip() == '': i += 1
    i += 1
    B = []
    for j in range(1, nl):
        vals = []
        while len(vals) < sizes[j]:
            if L[i].strip(): vals += [float(x) for x in L[i].split()]
            i += 1
        B.append(np.array(vals))
        while i < len(L) and L[i].strip() == '': i += 1
    i += 1
    R = []
    while len(R) < sizes[0] + sizes[-1]:
        if L[i].strip(): R.append([float(x) for x in L[i].split()])
        i += 1
    act = 'leaky_relu'
    for l in L[i:]:
        if l.startswith('hidden_activation'): act = l.split()[1]
    return W, B, np.array(R), act


def evaluate(net, rho, E):  # model.md eqs. (25)-(27), (26s); §7.2
    W, B, R, act = net
    x = np.vstack([(rho - R[0, 0]) / (R[0, 1] - R[0, 0]), (E - R[1, 0]) / (R[1, 1] - R[1, 0])])
    for j, (w, b) in enumerate(zip(W, B)):
        z = w @ x + b[:, None]
        if j < len(W) - 1:
            x = np.where(z >= 0, z, 0.01 * z) if act == 'leaky_relu' else 0.01 * z + 0.99 * (np.logaddexp(0, z) - np.log(2))
        else:
            x = 1 / (1 + np.exp(-z))
    return R[2:, 0:1] + x * (R[2:, 1:2] - R[2:, 0:1])  # P, T, K


def fit_at(x, y, xq):
    s = max(np.max(np.abs(x - xq)), 1e-300); u = (x - xq) / s
    return np.linalg.lstsq(np.vstack([np.ones_like(u), u, u * u]).T, y, rcond=None)[0][0]


def window(i, n, w):
    lo = min(max(i - w // 2, 0), n - 1 - w)
    return range(lo, lo + w + 1)


def smooth(x, y, w=21, exclude=True):
    n = len(x); w = min(w, n - 1)
    return np.array([fit_at(x[[k for k in window(i, n, w) if k != i or not exclude]],
                            y[[k for k in window(i, n, w) if k != i or not exclude]], x[i]) for i in range(n)])


def noise(x, y, w):
    return np.sqrt(np.mean((y - smooth(x, y, w)) ** 2))


def branch(d):  # compression branch in time order
    st = d['strain'][:]; o = np.argsort(st)[::-1]; m = st[o] < 0
    return d['rho'][:][o][m], d['E'][:][o][m], d['P'][:][o][m]


def main():
    net = read_annp(sys.argv[1]); f = h5py.File(sys.argv[2], 'r')
    Tr = f['dataset/T'][:].max() - f['dataset/T'][:].min()
    print('## 1. Noise floor of the test T error (T data range %.0f K)\n' % Tr)
    print('| isotherm | sigma_E kJ/kg | c_v J/(kg K) | sigma_E/c_v K (% of range) | expected mean |err| = 0.8 sigma % '
          '| T error at raw inputs mean / max % | at smoothed inputs mean / max % |')
    print('|---|---|---|---|---|---|---|')
    er_all, es_all = [], []
    for g in sorted(f['validation/isotherms'], key=lambda s: float(s[1:-1])):
        d = f['validation/isotherms/' + g]
        rho, E, T = d['rho'][:], d['E'][:], d['T'][:]
        o = np.argsort(rho); rho, E, T = rho[o], E[o], T[o]
        Es = smooth(rho, E, exclude=False)
        er = np.abs(evaluate(net, rho, E)[1] - T) / Tr; es = np.abs(evaluate(net, rho, Es)[1] - T) / Tr
        cv = np.median(20.0 / (evaluate(net, rho, E + 10)[1] - evaluate(net, rho, E - 10)[1]))
        sE = float(d.attrs['noise_E_J_per_kg'])
        er_all.append(er); es_all.append(es)
        print(f'| {g} | {sE/1e3:.3f} | {cv:.0f} | {sE/cv:.2f} ({100*sE/cv/Tr:.3f}) | {80*sE/cv/Tr:.3f} | '
              f'{100*er.mean():.3f} / {100*er.max():.2f} | {100*es.mean():.3f} / {100*es.max():.2f} |')
    er, es = np.concatenate(er_all), np.concatenate(es_all)
    print(f'| both | | | | | {100*er.mean():.3f} / {100*er.max():.2f} | {100*es.mean():.3f} / {100*es.max():.2f} |\n')
    Kd = f['dataset/K'][:]; Kr = Kd.max() - Kd.min()
    print('K (data range %.0f GPa): the target K scatters too (its own noise_K_Pa), so a smoothed target beside smoothed inputs\n' % (Kr / 1e9))
    print('| isotherm | sigma_K GPa (% of range) | K error at raw inputs and targets mean / max % | smoothed inputs and targets mean / max % |')
    print('|---|---|---|---|')
    ka, kb = [], []
    for g in sorted(f['validation/isotherms'], key=lambda s: float(s[1:-1])):
        d = f['validation/isotherms/' + g]
        rho, E, K = d['rho'][:], d['E'][:], d['K'][:]
        o = np.argsort(rho); rho, E, K = rho[o], E[o], K[o]
        Es, Ks = smooth(rho, E, exclude=False), smooth(rho, K, exclude=False)
        a = np.abs(evaluate(net, rho, E)[2] - K) / Kr; b = np.abs(evaluate(net, rho, Es)[2] - Ks) / Kr
        ka.append(a); kb.append(b); sK = float(d.attrs['noise_K_Pa'])
        print(f'| {g} | {sK/1e9:.3f} ({100*sK/Kr:.3f}) | {100*a.mean():.3f} / {100*a.max():.2f} | {100*b.mean():.3f} / {100*b.max():.2f} |')
    a, b = np.concatenate(ka), np.concatenate(kb)
    print(f'| both | | {100*a.mean():.3f} / {100*a.max():.2f} | {100*b.mean():.3f} / {100*b.max():.2f} |\n')
    print('## 2. Longer blocks: k consecutive 50-step blocks merged (compression branches)\n')
    print('| isotherm | blocks | sigma_E kJ/kg, k = 1 / 2 / 4 / 8 | sigma_P MPa, k = 1 / 2 / 4 / 8 |')
    print('|---|---|---|---|')
    groups = [('isotherms/' + g) for g in sorted(f['isotherms'], key=lambda s: float(s[1:-1]))] + \
             [('validation/isotherms/' + g) for g in sorted(f['validation/isotherms'], key=lambda s: float(s[1:-1]))]
    for g in groups:
        rho, E, P = branch(f[g]); sE, sP = [], []
        for k in (1, 2, 4, 8):
            n = len(rho) // k
            r, e, p = (a[:n * k].reshape(n, k).mean(1) for a in (rho, E, P))
            sE.append(noise(r, e, max(21 // k, 8))); sP.append(noise(r, p, max(21 // k, 8)))
        print(f'| {g} | {len(rho)} | ' + ' / '.join('%.3f' % (s / 1e3) for s in sE) + ' | ' +
              ' / '.join('%.1f' % (s / 1e6) for s in sP) + ' |')
    print('\n## 3. Residual autocorrelation, lag 1 / 2 / 4 / 8 / 16 blocks\n')
    print('| isotherm | E | P |\n|---|---|---|')
    for g in groups:
        rho, E, P = branch(f[g]); row = []
        for y in (E, P):
            r = y - smooth(rho, y, w=61, exclude=False); r = r - r.mean()
            row.append(' / '.join('%.2f' % (np.dot(r[:-l], r[l:]) / np.dot(r, r)) for l in (1, 2, 4, 8, 16)))
        print(f'| {g} | {row[0]} | {row[1]} |')


if __name__ == '__main__':
    main()
