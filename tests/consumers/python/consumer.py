#!/usr/bin/python3
"""Consumer of an installed annsph Python module (PYTHONPATH set to the prefix's site-packages):
the same P, T, K as eos-query on the reference states, the same FILE:LINE message for a
malformed file, and exceptions, not crashes, for bad handles and inputs.
usage: consumer.py EOS REFERENCE.csv MALFORMED.ANNp EXPECTED_ERROR.txt [PREFIX]"""
import os, sys, threading
import numpy as np
import annsph

eos_path, ref_path, bad_path, msg_path = sys.argv[1:5]
if len(sys.argv) > 5:
    assert os.path.realpath(annsph.__file__).startswith(os.path.realpath(sys.argv[5])), annsph.__file__
failures = []

def expect(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what, file=sys.stderr)

def raises(exc, f):
    try:
        f()
    except exc as e:
        return str(e)
    return None

ref = np.genfromtxt(ref_path, delimiter=",", names=True)
rho, E = ref["rho_kg_m3"], ref["E_J_kg"]
expect(len(rho) == 1000, "1000 reference states")
eos = annsph.Eos(eos_path, policy="clamp")
P, T, K, inside = eos.evaluate(rho, E)
for name, got, want in (("P", P, ref["P_Pa"]), ("T", T, ref["T_K"]), ("K", K, ref["K_Pa"])):
    rel = np.abs(got - want) / np.abs(want)
    expect(rel.max() <= 1e-12, f"{name} differs from eos-query by {rel.max():.3g} relative")
expect(np.array_equal(inside, ref["in_range"] == 1) and (~inside).sum() > 0, "in-range flags")
expect(np.array_equal(eos.in_range(rho, E), inside), "in_range()")

# any stride: a column of a 2-D array and a reversed view give the same values
both = np.stack([rho, E], axis=1)
P2 = eos.evaluate(both[:, 0], both[:, 1])[0]
expect(np.array_equal(P2, P), "strided columns")
expect(np.array_equal(eos.evaluate(rho[::-1], E[::-1])[0], P[::-1]), "reversed view")
expect(eos.evaluate(rho.reshape(10, 100), E.reshape(10, 100))[0].shape == (10, 100), "shape kept")

d = eos.derivatives(rho[:5], E[:5])
h = 1e-3
fd = (eos.evaluate(rho[:5] + h, E[:5])[0] - eos.evaluate(rho[:5] - h, E[:5])[0]) / (2 * h)
inn = inside[:5]
expect(np.allclose(d["dP_drho"][inn], fd[inn], rtol=1e-5), "dP/drho against finite differences")

box = eos.box
Ei, Pi, Ki, ok = eos.inverse_T(np.array([9000.0]), np.array([400.0]))
if ok[0]:
    expect(abs(eos.evaluate(np.array([9000.0]), Ei)[1][0] - 400.0) < 1e-6, "inverse_T round trip")
r, e, k, ok2 = eos.inverse_PT(Pi, np.array([400.0]))
expect(ok2[0] and abs(r[0] - 9000.0) < 1e-3 * 9000.0, "inverse_PT round trip")

# threads share one Eos; the GIL is released in the batch call
big_rho, big_E = np.repeat(rho, 50), np.repeat(E, 50)
results = [None] * 4
def work(i):
    results[i] = eos.evaluate(big_rho, big_E)[0]
threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
for t in threads: t.start()
for t in threads: t.join()
expect(all(np.array_equal(x, np.repeat(P, 50)) for x in results), "threads on one Eos")

expected = open(msg_path).readline().rstrip("\n")
msg = raises(annsph.EosError, lambda: annsph.Eos(bad_path))
expect(msg == expected, f"malformed-file message {msg!r}, expected {expected!r}")

expect(raises(ValueError, lambda: eos.evaluate(rho, E[:10])) is not None, "length mismatch")
expect(raises(ValueError, lambda: eos.evaluate(np.array([np.nan]), np.array([1e5]))) is not None, "NaN")
expect(raises(ValueError, lambda: annsph.Eos(eos_path, policy="sometimes")) is not None, "bad policy")
strict = annsph.Eos(eos_path)
expect(raises(annsph.OutOfRangeError, lambda: strict.evaluate(np.array([1.0]), np.array([1e5]))) is not None,
       "error policy")
eos.close()
expect(raises(annsph.EosError, lambda: eos.evaluate(rho, E)) is not None, "closed handle")

if failures:
    sys.exit(1)
print(f"consumer.py: {len(rho)} states agree with eos-query ({(~inside).sum()} outside the box), bad input handled")
