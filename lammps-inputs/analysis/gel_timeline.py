#!/usr/bin/env python3
"""Bonds and clusters over time in a spinner_gel run directory (stand-in until the analysis tool).

    gel_timeline.py OUTDIR [OUTDIR ...] [--zeta 0.01] [--plot FILE.png] [--label A,B,...]
    gel_timeline.py --selftest        exact checks on hand-made configurations

For every frame of OUTDIR/particles.dump: bonds (pairs whose surface gap, in the x-y plane with
periodic x and y, is below zeta_a; zeta_a from run_info.txt, else --zeta), bonds formed and
broken since the previous frame, the largest-cluster fraction N_lc/N, the monomer fraction, the
number of clusters and whether a cluster percolates (wraps the periodic box: two paths to one
sphere through bonds differ by a box vector). Writes OUTDIR/gel_timeline.csv; prints a summary
(the first omega t with N_lc/N >= 0.5, the percolation time, bonds formed/broken in total).
With --plot, draws N_lc/N and the bond count against omega t for all OUTDIRs in one figure.
"""
import argparse
import gzip
import os
import sys

import numpy as np


def read_info(out):
    info = {}
    path = os.path.join(out, "run_info.txt")
    if os.path.exists(path):
        for line in open(path):
            parts = line.split(None, 1)
            if len(parts) == 2:
                info[parts[0]] = parts[1].strip()
    return info


def frames(path):
    """Yield (step, box lengths (Lx, Ly), columns, rows) for each frame of a LAMMPS text dump."""
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt") as f:
        while True:
            line = f.readline()
            if not line:
                return
            if not line.startswith("ITEM: TIMESTEP"):
                continue
            step = int(f.readline())
            f.readline()
            n = int(f.readline())
            f.readline()
            box = [tuple(map(float, f.readline().split()[:2])) for _ in range(3)]
            cols = f.readline().split()[2:]
            rows = np.loadtxt([f.readline() for _ in range(n)], ndmin=2)
            yield step, (box[0][1] - box[0][0], box[1][1] - box[1][0]), cols, rows


def bonds_of(xy, radius, box, zeta, gaps=None):
    """Pairs (i < j) with in-plane gap below zeta under the minimum image, and their image shift
    (and, when a list is given as gaps, their gaps appended to it)."""
    L = np.asarray(box)
    reach = 2 * radius.max() + zeta
    ncell = np.maximum((L // reach).astype(int), 1)
    cell = np.floor((xy % L) / (L / ncell)).astype(int) % ncell
    members = {}
    for i, (cx, cy) in enumerate(cell):
        members.setdefault((cx, cy), []).append(i)
    pairs, shifts = [], []
    for (cx, cy), mine in members.items():
        near = {((cx + a) % ncell[0], (cy + b) % ncell[1]) for a in (-1, 0, 1) for b in (-1, 0, 1)}
        others = np.array(sorted(j for c in near for j in members.get(c, [])))
        for i in mine:
            js = others[others > i]
            if len(js) == 0:
                continue
            dvec = xy[js] - xy[i]
            img = np.round(dvec / L)
            dvec -= img * L
            gap = np.hypot(dvec[:, 0], dvec[:, 1]) - radius[i] - radius[js]
            ok = gap < zeta
            pairs.extend((i, j) for j in js[ok])
            shifts.extend(img[ok])
            if gaps is not None:
                gaps.extend(gap[ok])
    return pairs, shifts


def clusters(n, pairs, shifts, xy, box):
    """Cluster sizes and whether any cluster wraps the box (non-zero winding)."""
    adj = [[] for _ in range(n)]
    L = np.asarray(box)
    for (i, j), s in zip(pairs, shifts):
        # position of j as seen from i through this bond (unwrapped by the minimum image)
        d = xy[j] - xy[i] - s * L
        adj[i].append((j, d))
        adj[j].append((i, -d))
    seen = np.full(n, -1)
    pos = np.zeros((n, 2))
    sizes, wraps = [], False
    for start in range(n):
        if seen[start] >= 0:
            continue
        label = len(sizes)
        seen[start] = label
        pos[start] = xy[start]
        stack, size = [start], 1
        while stack:
            i = stack.pop()
            for j, d in adj[i]:
                p = pos[i] + d
                if seen[j] < 0:
                    seen[j] = label
                    pos[j] = p
                    stack.append(j)
                    size += 1
                elif np.any(np.abs(p - pos[j]) > 0.5 * L):
                    wraps = True
        sizes.append(size)
    return np.array(sizes), wraps


def cluster_size_per_sphere(n, pairs):
    """For each sphere, the size of the cluster it belongs to (union-find over the bonds)."""
    parent = np.arange(n)

    def root(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i
    for i, j in pairs:
        a, b = root(i), root(j)
        if a != b:
            parent[a] = b
    roots = np.array([root(i) for i in range(n)])
    _, inverse, counts = np.unique(roots, return_inverse=True, return_counts=True)
    return counts[inverse]


def timeline(out, zeta_default):
    info = read_info(out)
    zeta = float(info.get("zeta_a", zeta_default))
    omega_dt = float(info["omega"]) * float(info["dt"]) if "omega" in info and "dt" in info else None
    rows_out, prev = [], None
    for step, box, cols, rows in frames(os.path.join(out, "particles.dump")):
        ids = rows[:, cols.index("id")].astype(int)
        order = np.argsort(ids)
        ids = ids[order]
        xy = rows[order][:, [cols.index("x"), cols.index("y")]]
        radius = rows[order][:, cols.index("radius")]
        pairs, shifts = bonds_of(xy, radius, box, zeta)
        bset = {(ids[i], ids[j]) for i, j in pairs}
        formed = len(bset - prev) if prev is not None else len(bset)
        broken = len(prev - bset) if prev is not None else 0
        prev = bset
        sizes, wraps = clusters(len(xy), pairs, shifts, xy, box)
        n = len(xy)
        # nearest-neighbour gap of each sphere (within 1 d), for the approach statistics
        near, gaps = [], []
        for (i, j) in bonds_of(xy, radius, box, 1.0, gaps)[0]:
            near.append((i, j))
        nn = np.full(n, 1.0)
        for (i, j), gp in zip(near, gaps):
            nn[i] = min(nn[i], gp)
            nn[j] = min(nn[j], gp)
        t = omega_dt * step if omega_dt else float(step)
        rows_out.append((step, t, len(bset), formed, broken, sizes.max() / n, np.sum(sizes == 1) / n,
                         len(sizes), int(wraps), min(gaps) if gaps else 1.0, np.median(nn)))
    arr = np.array(rows_out)
    header = "step,omega_t,bonds,formed,broken,nlc_frac,monomer_frac,clusters,percolating,min_gap,median_nn_gap"
    np.savetxt(os.path.join(out, "gel_timeline.csv"), arr, delimiter=",", header=header, comments="",
               fmt=["%d", "%.4f", "%d", "%d", "%d", "%.5f", "%.5f", "%d", "%d", "%.5f", "%.5f"])
    return arr, info, omega_dt is not None


def summary(out, arr, info):
    t, bonds, nlc, perc = arr[:, 1], arr[:, 2], arr[:, 5], arr[:, 8]
    half = t[np.argmax(nlc >= 0.5)] if np.any(nlc >= 0.5) else None
    tp = t[np.argmax(perc > 0)] if np.any(perc > 0) else None
    n = info.get("N", "?")
    print(f"{out}: N = {n}, {len(arr)} frames to omega t = {t[-1]:.2f}: bonds {int(bonds[-1])}, "
          f"N_lc/N {nlc[-1]:.3f}, monomers {arr[-1, 6]:.3f}; formed {int(arr[1:, 3].sum())}, "
          f"broken {int(arr[1:, 4].sum())} (between frames); "
          f"N_lc/N >= 0.5 at omega t = {'-' if half is None else f'{half:.2f}'}; "
          f"percolation at omega t = {'-' if tp is None else f'{tp:.2f}'}; "
          f"median nearest-neighbour gap {arr[0, 10]:.3f} -> {arr[-1, 10]:.3f} d, smallest gap at the end {arr[-1, 9]:.4f} d")


def plot(results, labels, path, time_is_omega_t):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for (arr, info), label in zip(results, labels):
        n = float(info.get("N", 1))
        line, = axes[0].plot(arr[:, 1], arr[:, 5], label=label)
        axes[1].plot(arr[:, 1], arr[:, 2] / n, color=line.get_color(), label=label)
        if np.any(arr[:, 8] > 0):
            axes[0].axvline(arr[np.argmax(arr[:, 8] > 0), 1], color=line.get_color(), ls="--", lw=0.8)
    xl = "omega t" if time_is_omega_t else "step"
    axes[0].set_xlabel(xl); axes[0].set_ylabel("N_lc / N (dashed: percolation)")
    axes[1].set_xlabel(xl); axes[1].set_ylabel("bonds per sphere")
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print(f"gel_timeline.py: wrote {path}")


def selftest():
    """Exact checks on hand-made configurations (gel_timeline.py --selftest)."""
    box, r = (10.0, 10.0), np.full(10, 0.5)
    # ten touching spheres around the periodic x direction, gaps 0.005 and one overlap: wraps
    ring = np.array([[0.25 + i * 1.005, 5.0] for i in range(10)])
    p, s = bonds_of(ring, r, box, 0.01)
    sizes, wraps = clusters(10, p, s, ring, box)
    assert len(p) == 10 and sizes.tolist() == [10] and wraps, (len(p), sizes, wraps)
    # five of them: a chain that does not wrap
    p, s = bonds_of(ring[:5], r[:5], box, 0.01)
    sizes, wraps = clusters(5, p, s, ring[:5], box)
    assert len(p) == 4 and sizes.tolist() == [5] and not wraps
    # a pair across the periodic boundary at gap 0.008 is a bond, at gap 0.012 it is not
    for gap, n in ((0.008, 1), (0.012, 0)):
        pair = np.array([[0.2, 3.0], [10.0 - 0.8 - gap, 3.0]])
        assert len(bonds_of(pair, r[:2], box, 0.01)[0]) == n, gap
    assert cluster_size_per_sphere(4, [(0, 1), (2, 3), (1, 0)]).tolist() == [2, 2, 2, 2]
    print("gel_timeline.py: self-test passed")


def main():
    if "--selftest" in sys.argv:
        selftest()
        return
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("outdirs", nargs="+")
    ap.add_argument("--zeta", type=float, default=0.01, help="bond range when run_info.txt has none")
    ap.add_argument("--plot", help="figure of N_lc/N and bonds vs omega t")
    ap.add_argument("--label", help="comma-separated legend labels")
    a = ap.parse_args()
    results, omega_t = [], True
    for out in a.outdirs:
        if not os.path.exists(os.path.join(out, "particles.dump")):
            sys.exit(f"gel_timeline.py: no particles.dump in {out}")
        arr, info, has_t = timeline(out, a.zeta)
        omega_t &= has_t
        summary(out, arr, info)
        results.append((arr, info))
    if a.plot:
        labels = a.label.split(",") if a.label else [os.path.basename(os.path.normpath(o)) for o in a.outdirs]
        plot(results, labels, a.plot, omega_t)


if __name__ == "__main__":
    main()
