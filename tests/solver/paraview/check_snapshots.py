# Run by pvpython (Debian's python3-paraview): opens a shot's XDMF index of its HDF5 snapshots with
# ParaView's XDMF readers and compares every time step's points and fields with the extended XYZ
# snapshots the solver wrote of the same states (its own numbers by another path: %.9g positions,
# %.6g fields). Usage: pvpython check_snapshots.py OUT_DIR. Exit status 0 when everything agrees.
import glob
import os
import sys

import numpy as np
from paraview import servermanager as sm
from paraview import simple
from vtkmodules.util.numpy_support import vtk_to_numpy


def read_xyz(path):
    with open(path) as f:
        n = int(f.readline())
        header = f.readline().split()
        rows = [f.readline().split() for _ in range(n)]
    props = next(h for h in header if h.startswith("Properties=")).split("=", 1)[1].split(":")
    time = float(next(h for h in header if h.startswith("Time=")).split("=", 1)[1])
    cols, k = {}, 1  # column 0 is the species
    for name, _, width in zip(props[0::3], props[1::3], props[2::3]):
        if name == "species":
            continue
        w = int(width)
        cols[name] = np.array([[float(r[k + c]) for c in range(w)] for r in rows])
        k += w
    return time, cols


def close(a, b, rtol):
    return a.shape == b.shape and bool(np.all(np.abs(a - b) <= rtol * np.abs(b) + 1e-300))


def main(out):
    folder = os.path.join(out, "snapshots")
    xyz = {}
    for p in sorted(glob.glob(os.path.join(folder, "snap_*.xyz"))) + [os.path.join(folder, "final.xyz")]:
        t, cols = read_xyz(p)
        xyz.setdefault(t, (p, cols))  # final at the time of the last snap_ is that state again
    failures = []
    for reader_name in ("XDMFReader", "Xdmf3ReaderS"):
        index = os.path.join(folder, "snapshots.xmf")
        reader = getattr(simple, reader_name)(
            **({"FileNames": [index]} if reader_name == "XDMFReader" else {"FileName": [index]}))
        times = list(reader.TimestepValues)
        print(f"{reader_name}: {len(times)} time steps, arrays {list(reader.PointData.keys())}")
        if len(times) != len(xyz):
            failures.append(f"{reader_name}: {len(times)} time steps, the solver wrote {len(xyz)} states")
            continue
        merged = simple.MergeBlocks(Input=reader)
        for t, (t_xyz, (path, cols)) in zip(times, sorted(xyz.items())):
            if abs(t - t_xyz) > 1e-8 * abs(t_xyz):
                failures.append(f"{reader_name}: time {t} against {t_xyz} of {path}")
            merged.UpdatePipeline(t)
            data = sm.Fetch(merged)
            points = vtk_to_numpy(data.GetPoints().GetData())
            checked = ["pos"]
            if not close(points, cols["pos"], 1e-8):
                failures.append(f"{reader_name} t={t}: positions differ from {path}")
            for name, ref in cols.items():
                if name == "pos":
                    continue
                arr = data.GetPointData().GetArray(name)
                if arr is None:
                    failures.append(f"{reader_name} t={t}: no array {name}")
                    continue
                v = vtk_to_numpy(arr).reshape(len(ref), -1)
                if not close(v, ref, 1e-5):  # %.6g: half a unit of the 6th digit
                    failures.append(f"{reader_name} t={t}: {name} differs from {path} "
                                    f"(max |diff| {np.max(np.abs(v - ref)):.3g})")
                checked.append(name)
            print(f"  t = {t:.6g} s: {len(points)} points, {', '.join(checked)} agree with {os.path.basename(path)}")
    for f in failures:
        print("FAILED:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
