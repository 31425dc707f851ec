#!/usr/bin/python3
"""Stress vs strain of the sheared lattice (shear.in) in both codes, and the modulus.

usage: shear.py RUNDIR k TAG [TAG ...]
Reads RUNDIR/TAG.log (thermo: step strain sigma). The modulus G is the slope of sigma(gamma) fitted
over 0.002 < gamma < 0.012 (the intercept takes the drag's constant viscous stress); central
springs k on the triangular lattice give G = sqrt(3) k / 4. Writes shear.md, shear.csv, shear.png.
"""
import math
import sys

import numpy as np


def thermo(path):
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
                    rows.append([float(x) for x in t])
                except ValueError:
                    pass
    if not rows:
        sys.exit(f"shear.py: no thermo rows in {path}")
    return np.array(rows)


def main():
    rundir, k, tags = sys.argv[1], float(sys.argv[2]), sys.argv[3:]
    g_theory = math.sqrt(3) * k / 4
    md = [f"central-spring theory G = sqrt(3) k / 4 = {g_theory:.6g} (k = {k:g})", "",
          "| run | G (fit 0.002-0.012) | G / theory | viscous intercept | peak stress | strain at peak |",
          "|---|---|---|---|---|---|"]
    data = {}
    with open(f"{rundir}/shear.csv", "w") as out:
        out.write("run,G,G_over_theory,intercept,peak_stress,strain_at_peak\n")
        for tag in tags:
            a = thermo(f"{rundir}/{tag}.log")
            gam, sig = a[:, 1], a[:, 2]
            sel = (gam > 0.002) & (gam < 0.012)
            G, c = np.polyfit(gam[sel], sig[sel], 1)
            i = int(np.argmax(sig))
            data[tag] = (gam, sig)
            md.append(f"| {tag} | {G:.6g} | {G / g_theory:.4f} | {c:.4g} | {sig[i]:.4g} | {gam[i]:.4f} |")
            out.write(f"{tag},{G:.8g},{G / g_theory:.6f},{c:.6g},{sig[i]:.6g},{gam[i]:.6g}\n")
    with open(f"{rundir}/shear.md", "w") as f:
        f.write("\n".join(md) + "\n")
    print("\n".join(md))
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4))
    for tag, (gam, sig) in data.items():
        ax.plot(gam, sig, ls="-" if "liggghts" in tag else "--", label=tag)
    gg = np.linspace(0, 0.03, 10)
    ax.plot(gg, g_theory * gg, color="k", lw=0.8, label="sqrt(3) k / 4 gamma")
    ax.set_xlabel("shear strain gamma")
    ax.set_ylabel("2D shear stress (force / length)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(f"{rundir}/shear.png", dpi=120)
    plt.close(fig)


if __name__ == "__main__":
    main()
