#!/usr/bin/env python3
"""The last frame of a run directory's particles.dump as a LAMMPS data file (atom_style sphere),
for lammps-inputs/rheology.in: spinner_gel.in writes no data file of its gel.

    python3 lammps-inputs/analysis/dump_to_data.py RUNDIR [--out RUNDIR/gel.data]

Columns are found by name (id, type, x, y, z, radius; diameter 1 when there is no radius); the sphere
density comes from RUNDIR/run_info.txt (`density`, else 10). Velocities are not written (the
rheology input starts from rest)."""
import argparse
import gzip
import os
import sys


def last_frame(path):
    opener = gzip.open if path.endswith(".gz") else open
    frame, lines = None, None
    with opener(path, "rt") as f:
        it = iter(f)
        for line in it:
            if line.startswith("ITEM: TIMESTEP"):
                step = int(next(it).split()[0])
                cur = {"step": step}
            elif line.startswith("ITEM: NUMBER OF ATOMS"):
                cur["n"] = int(next(it).split()[0])
            elif line.startswith("ITEM: BOX BOUNDS"):
                if "xy" in line:
                    sys.exit(f"dump_to_data.py: {path}: a tilted box in frame {cur['step']}; need an orthogonal one")
                cur["box"] = [tuple(map(float, next(it).split()[:2])) for _ in range(3)]
            elif line.startswith("ITEM: ATOMS"):
                cols = line.split()[2:]
                rows = []
                for _ in range(cur["n"]):
                    rows.append(next(it).split())
                if len(rows) == cur["n"] and all(len(r) == len(cols) for r in rows):
                    frame, lines = dict(cur, cols=cols), rows
    if frame is None:
        sys.exit(f"dump_to_data.py: {path}: no complete frame")
    return frame, lines


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("rundir")
    ap.add_argument("--out", help="data file (default RUNDIR/gel.data)")
    a = ap.parse_args()
    dump = os.path.join(a.rundir, "particles.dump")
    if not os.path.isfile(dump) and os.path.isfile(dump + ".gz"):
        dump += ".gz"
    if not os.path.isfile(dump):
        sys.exit(f"dump_to_data.py: no particles.dump[.gz] in {a.rundir}")
    density = 10.0
    info = os.path.join(a.rundir, "run_info.txt")
    if os.path.isfile(info):
        for line in open(info):
            p = line.split()
            if len(p) == 2 and p[0] == "density":
                density = float(p[1])
    frame, rows = last_frame(dump)
    c = {name: i for i, name in enumerate(frame["cols"])}
    for need in ("id", "type", "x", "y", "z"):
        if need not in c:
            sys.exit(f"dump_to_data.py: {dump}: no column '{need}' (columns: {' '.join(frame['cols'])})")
    ntypes = max(int(r[c["type"]]) for r in rows)
    out = a.out or os.path.join(a.rundir, "gel.data")
    (xlo, xhi), (ylo, yhi), (zlo, zhi) = frame["box"]
    with open(out, "w") as f:
        f.write(f"LAMMPS data file: last frame (step {frame['step']}) of {dump}, by dump_to_data.py\n\n")
        f.write(f"{len(rows)} atoms\n{ntypes} atom types\n\n")
        f.write(f"{xlo:.16g} {xhi:.16g} xlo xhi\n{ylo:.16g} {yhi:.16g} ylo yhi\n{zlo:.16g} {zhi:.16g} zlo zhi\n\n")
        f.write("Atoms # sphere\n\n")
        for r in sorted(rows, key=lambda r: int(r[c["id"]])):
            dia = 2.0 * float(r[c["radius"]]) if "radius" in c else 1.0
            f.write(f"{r[c['id']]} {r[c['type']]} {dia:.16g} {density:.16g} {r[c['x']]} {r[c['y']]} {r[c['z']]}\n")
    print(f"dump_to_data.py: {out}: {len(rows)} spheres from step {frame['step']} of {dump}")


if __name__ == "__main__":
    main()
