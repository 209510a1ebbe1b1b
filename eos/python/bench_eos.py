#!/usr/bin/python3
"""Evaluations per second of annsph.Eos.evaluate on numpy arrays (the states eos-bench --eos
uses): contiguous float64, a strided view (copied once), and 2 Python threads sharing one Eos
(the GIL is released in the batch call). Best of 3 after a warm-up; prints figures.
usage: bench_eos.py EOS [N]   (PYTHONPATH=build/python or the installed site-packages)"""
import sys, threading, time
import numpy as np
import annsph

def best_rate(n, f):
    f()
    best = 0.0
    for _ in range(3):
        t0 = time.perf_counter()
        f()
        best = max(best, n / (time.perf_counter() - t0))
    return best

def main():
    path = sys.argv[1]
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 1_000_000
    eos = annsph.Eos(path, policy="warn")
    (r0, r1), (e0, e1) = eos.box["rho"], eos.box["E"]
    i = np.arange(n, dtype=np.int64)
    rho = r0 + (r1 - r0) * ((i * 7919) % n).astype(np.float64) / n
    E = e0 + (e1 - e0) * ((i * 104729) % n).astype(np.float64) / n
    contiguous = best_rate(n, lambda: eos.evaluate(rho, E))
    both = np.stack([rho, E], axis=1)  # columns of a 2-D array: stride 16 bytes
    strided = best_rate(n, lambda: eos.evaluate(both[:, 0], both[:, 1]))
    half = n // 2
    def two_threads():
        ts = [threading.Thread(target=eos.evaluate, args=(rho[k * half:(k + 1) * half], E[k * half:(k + 1) * half]))
              for k in range(2)]
        for t in ts: t.start()
        for t in ts: t.join()
    threaded = best_rate(2 * half, two_threads)
    print(f"bench_eos.py: {path}, {n} states, best of 3 (evaluations/s)\n"
          f"  Python evaluate, contiguous float64   {contiguous / 1e6:8.2f} M/s\n"
          f"  Python evaluate, strided columns      {strided / 1e6:8.2f} M/s\n"
          f"  Python evaluate, 2 threads, one Eos   {threaded / 1e6:8.2f} M/s")

if __name__ == "__main__":
    main()
