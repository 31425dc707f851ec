#!/usr/bin/python3
"""Bonds and clusters over time of the dry aggregation runs (aggregate.in), and wall time per
atom-step, for LIGGGHTS 3.8 and lmp_spinner side by side (docs/LIGGGHTS.md).

usage: clusters.py RUNDIR DT TAG [TAG ...]
Each TAG has RUNDIR/TAG.dump (id x y) and RUNDIR/TAG.log. A bond is a pair with surface gap
below 0.01 d (centre distance < 1.01, d = 1), across the periodic images in x and y (minimum image);
clusters are the connected components of the bond graph. Writes RUNDIR/clusters.csv (every frame
of every run), clusters.md (last frame, timing) and clusters.png.
"""
import re
import sys

import numpy as np

BOND = 1.01  # centre distance of a bond: gap < 0.01 d


def frames(path):
    """(step, L_x, L_y, positions sorted by id) for every frame of a LAMMPS/LIGGGHTS custom dump."""
    with open(path) as f:
        lines = f.read().split("\n")
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1])
            n = int(lines[i + 3])
            b = [[float(v) for v in lines[i + 5 + j].split()[:2]] for j in range(2)]
            cols = lines[i + 8].split()[2:]
            data = np.array([[float(v) for v in lines[i + 9 + j].split()] for j in range(n)])
            data = data[np.argsort(data[:, cols.index("id")])]
            xy = data[:, [cols.index("x"), cols.index("y")]]
            yield step, b[0][1] - b[0][0], b[1][1] - b[1][0], xy
            i += 9 + n
        else:
            i += 1


def clusters(xy, lx, ly):
    """Bond count and cluster sizes (union-find over bonded pairs, minimum image)."""
    n = len(xy)
    parent = np.arange(n)

    def find(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    nbonds = 0
    for i in range(n - 1):
        d = xy[i + 1:] - xy[i]
        d[:, 0] -= lx * np.round(d[:, 0] / lx)
        d[:, 1] -= ly * np.round(d[:, 1] / ly)
        js = np.nonzero(np.einsum("ij,ij->i", d, d) < BOND * BOND)[0] + i + 1
        nbonds += len(js)
        for j in js:
            a, b = find(i), find(j)
            if a != b:
                parent[a] = b
    roots = np.array([find(a) for a in range(n)])
    sizes = np.bincount(roots)
    sizes = sizes[sizes > 0]
    return nbonds, sizes


def kinetic(path):
    """(step, ke) rows of the thermo table (step atoms ke) of a log."""
    rows, inside = [], False
    with open(path) as f:
        for line in f:
            t = line.split()
            if t and t[0] == "Step":
                inside = True
            elif line.startswith("Loop time"):
                inside = False
            elif inside and len(t) == 3:
                try:
                    rows.append([float(t[0]), float(t[2])])
                except ValueError:
                    pass
    return np.array(rows)


def timing(path):
    """(loop seconds, ranks, steps, atoms) from the log's Loop time line."""
    with open(path) as f:
        m = re.search(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", f.read())
    if not m:
        sys.exit(f"clusters.py: no Loop time line in {path}")
    return float(m.group(1)), int(m.group(2)), int(m.group(3)), int(m.group(4))


def main():
    rundir, dt, tags = sys.argv[1], float(sys.argv[2]), sys.argv[3:]
    series, ke = {}, {}
    with open(f"{rundir}/clusters.csv", "w") as out:
        out.write("run,step,time,bonds_per_sphere,clusters,largest_fraction,weight_mean_size,monomer_fraction\n")
        for tag in tags:
            rows = []
            for step, lx, ly, xy in frames(f"{rundir}/{tag}.dump"):
                nb, sizes = clusters(xy, lx, ly)
                n = len(xy)
                row = (step * dt, 2.0 * nb / n, len(sizes), sizes.max() / n, float((sizes**2).sum()) / n,
                       float((sizes == 1).sum()) / n)
                rows.append(row)
                out.write(f"{tag},{step}," + ",".join(f"{v:.6g}" for v in row) + "\n")
            series[tag] = np.array(rows)
            ke[tag] = kinetic(f"{rundir}/{tag}.log")
    # timing and the last frame
    md = ["| run | ranks | bonds per sphere | clusters | largest cluster / N | weight-mean size | monomers / N "
          "| loop time (s) | wall time per atom-step (us) |", "|---|---|---|---|---|---|---|---|---|"]
    for tag in tags:
        t, p, steps, n = timing(f"{rundir}/{tag}.log")
        last = series[tag][-1]
        md.append(f"| {tag} | {p} | {last[1]:.3f} | {int(last[2])} | {last[3]:.3f} | {last[4]:.2f} | {last[5]:.3f} "
                  f"| {t:.2f} | {1e6 * t / (steps * n):.3f} |")
    # where two runs from the same start part: relative kinetic-energy difference at each thermo step
    md.append("")
    md.append("relative kinetic-energy difference between runs (thermo steps " +
              " ".join(str(int(s)) for s in ke[tags[0]][:6, 0]) + " ...):")
    md.append("")
    twins = [(a, b) for i, a in enumerate(tags) for b in tags[i + 1:]
             if a.replace("np1", "np2") == b or a.replace("liggghts", "lmp_spinner") == b or
             (a.startswith("lmp_spinner_soft") and b == a.replace("soft", "adhesion"))]
    for a, b in twins or [(a, b) for i, a in enumerate(tags) for b in tags[i + 1:]]:
        m = min(len(ke[a]), len(ke[b]))
        rel = np.abs(ke[a][:m, 1] - ke[b][:m, 1]) / ke[a][:m, 1]
        md.append(f"- {a} vs {b}: " + " ".join(f"{v:.1e}" for v in rel[:6]))
    with open(f"{rundir}/clusters.md", "w") as f:
        f.write("\n".join(md) + "\n")
    print("\n".join(md))
    plot(rundir, series)


def plot(rundir, series):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axs = plt.subplots(1, 3, figsize=(12, 3.6))
    for tag, s in series.items():
        ls = "-" if "liggghts" in tag else ("--" if "soft" in tag else ":")
        lw = 2 if tag.endswith("np1") else 1
        for ax, col, name in zip(axs, (1, 2, 3), ("bonds per sphere", "clusters", "largest cluster / N")):
            ax.plot(s[:, 0], s[:, col], ls=ls, lw=lw, label=tag)
            ax.set_xlabel("time (lj)")
            ax.set_ylabel(name)
    axs[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(f"{rundir}/clusters.png", dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
