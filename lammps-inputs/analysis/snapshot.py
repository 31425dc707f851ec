#!/usr/bin/env python3
"""Snapshot of a spinner run: the last particle frame of a LAMMPS dump drawn over the fluid
speed of the last slice at z = 0.5 d (fix lb/spinner output), as PNG. Spheres are filled by the
size of their cluster (bonds: gap below zeta_a, from run_info.txt, else 0.01 d; see gel_timeline.py).

    snapshot.py OUTDIR        reads OUTDIR/particles.dump and OUTDIR/slice.*.csv,
                              writes OUTDIR/snapshot.png
"""
import glob
import os
import sys

import numpy as np


def last_frame(path):
    frames, lines = [], open(path).read().splitlines()
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1])
            n = int(lines[i + 3])
            box = [list(map(float, lines[i + 5 + k].split()[:2])) for k in range(3)]
            cols = lines[i + 8].split()[2:]
            rows = np.array([list(map(float, l.split())) for l in lines[i + 9:i + 9 + n]])
            frames.append((step, box, cols, rows))
            i += 9 + n
        else:
            i += 1
    if not frames:
        raise SystemExit(f"no frames in {path}")
    return frames[-1]


def main(out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle

    step, box, cols, rows = last_frame(os.path.join(out, "particles.dump"))
    x, y, r = rows[:, cols.index("x")], rows[:, cols.index("y")], rows[:, cols.index("radius")]
    fig, ax = plt.subplots(figsize=(6, 6.6))
    slices = sorted(glob.glob(os.path.join(out, "slice.*.csv")), key=lambda f: int(f.split(".")[-2]))
    if slices:
        data = np.loadtxt(slices[-1], delimiter=",", comments="#", skiprows=2)
        nx = len(np.unique(data[:, 0]))
        ny = len(data) // nx
        speed = data[:, 6].reshape(ny, nx)
        im = ax.imshow(speed, origin="lower", extent=[box[0][0], box[0][1], box[1][0], box[1][1]], cmap="Blues_r")
        fig.colorbar(im, ax=ax, label="fluid speed at z = 0.5 d")
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import gel_timeline
    info = gel_timeline.read_info(out)
    xy = np.column_stack([x, y])
    Lbox = (box[0][1] - box[0][0], box[1][1] - box[1][0])
    pairs, shifts = gel_timeline.bonds_of(xy, r, Lbox, float(info.get("zeta_a", 0.01)))
    label_size = gel_timeline.cluster_size_per_sphere(len(x), pairs)
    patches = PatchCollection([Circle((a, b), c) for a, b, c in zip(x, y, r)], cmap="autumn_r",
                              edgecolor="white", linewidth=0.5)
    patches.set_array(np.log10(label_size))
    patches.set_clim(0, max(1.0, np.log10(len(x))))
    ax.add_collection(patches)
    fig.colorbar(patches, ax=ax, label="log10 cluster size", orientation="horizontal", fraction=0.05, pad=0.08)
    ax.set_xlim(*box[0]); ax.set_ylim(*box[1]); ax.set_aspect("equal")
    t = (f"omega t = {float(info['omega']) * float(info['dt']) * step:.1f}"
         if "omega" in info and "dt" in info else f"step {step}")
    ax.set_title(f"{len(x)} spinners, {t}, {len(pairs)} bonds, largest cluster {label_size.max()}", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "snapshot.png"), dpi=110)
    print(f"snapshot.py: wrote {os.path.join(out, 'snapshot.png')}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
