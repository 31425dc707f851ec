#!/usr/bin/env python3
"""Analysis of the lubrication check (paper Fig. 1f): the load on the driven sphere against the
surface gap, with and without corrections, against the near-contact resistance functions of
Jeffrey & Onishi (1984, as corrected by Townsend 2018), xi = h/a, l = ln(1/xi):
  normal:   F = 6 pi eta a U X^A_11,  X^A_11 = 1/(4 xi) + (9/40) l + 0.9954 + (3/112) xi l
  sliding:  F = 6 pi eta a U Y^A_11,  Y^A_11 = (1/6) l + 0.9983
  rotation: T = 8 pi eta a^3 W Y^C_11, Y^C_11 = (1/5) l + 0.7028 + (47/250) xi l
Writes fig1f.png and fig1f.csv into the output folder and prints a table.
"""
import glob
import math
import os
import sys

import numpy as np

ETA, A, U_NORMAL, U_SLIDE, W = 1.0, 0.5, 0.02, 0.005, 0.04


def xa(xi):
    l = np.log(1 / xi)
    return 1 / (4 * xi) + 9 / 40 * l + 0.9954 + 3 / 112 * xi * l


def ya(xi):
    return np.log(1 / xi) / 6 + 0.9983


def yc(xi):
    l = np.log(1 / xi)
    return l / 5 + 0.7028 + 47 / 250 * xi * l


def thermo(log):
    rows, inside = [], False
    for line in open(log):
        t = line.split()
        if t and t[0] == "Step":
            inside = True
            continue
        if t and t[0] == "Loop":
            inside = False
        elif inside:
            try:
                rows.append([float(v) for v in t])
            except ValueError:
                pass
    return np.array(rows)


def result(log):
    for line in open(log):
        if line.startswith("RESULT"):
            w = line.split()
            return {w[i]: w[i + 1] for i in range(1, len(w) - 1, 2)}
    raise SystemExit(f"no RESULT in {log}")


def main(out):
    table = {}
    for lub in (0, 1):
        rows = thermo(os.path.join(out, f"normal_lub{lub}.log"))
        rows = rows[rows[:, 1] > 0]
        # skip the start-up (the first 0.05 d of the approach), order by gap
        rows = rows[rows[:, 1] < rows[0, 1] - 0.05]
        rows = rows[np.argsort(rows[:, 1])]
        table[("normal", lub)] = (rows[:, 1], -rows[:, 2] / (6 * math.pi * ETA * A * U_NORMAL))
        for mode, col, scale in (("sliding", "fy", 6 * math.pi * ETA * A * U_SLIDE),
                                 ("rotation", "tz", 8 * math.pi * ETA * A**3 * W)):
            pts = []
            for log in glob.glob(os.path.join(out, f"{mode}_lub{lub}_gap*.log")):
                r = result(log)
                pts.append((float(r["gap"]), -float(r[col]) / scale))
            pts.sort()
            table[(mode, lub)] = (np.array([p[0] for p in pts]), np.array([p[1] for p in pts]))
    theory = {"normal": xa, "sliding": ya, "rotation": yc}
    with open(os.path.join(out, "fig1f.csv"), "w") as f:
        f.write("mode,lubrication,gap_over_d,load_over_stokes,theory\n")
        for (mode, lub), (g, v) in sorted(table.items()):
            for a, b in zip(g, v):
                f.write(f"{mode},{lub},{a},{b},{theory[mode](a / A)}\n")
    print("load / Stokes scale (6 pi eta a U or 8 pi eta a^3 W) on the driven sphere")
    for mode in ("normal", "sliding", "rotation"):
        print(f"{mode}:")
        for gap in (0.003, 0.01, 0.03, 0.1, 0.3):
            vals = []
            for lub in (0, 1):
                g, v = table[(mode, lub)]
                vals.append(np.interp(math.log(gap), np.log(g), v) if len(g) > 1 else float("nan"))
            print(f"  gap {gap:6.3f} d: LB {vals[0]:8.3f}   LB + lubrication {vals[1]:8.3f}   "
                  f"theory (near contact) {theory[mode](gap / A):8.3f}")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(3, 1, figsize=(4.5, 9), sharex=True)
        for ax, mode in zip(axes, ("normal", "sliding", "rotation")):
            gg = np.logspace(-3.3, 0, 100)
            ax.loglog(gg, theory[mode](gg / A), color="grey", label="theory (near contact)")
            for lub, style in ((0, "s--"), (1, "o-")):
                g, v = table[(mode, lub)]
                ax.loglog(g, np.abs(v), style, ms=3, label="with corrections" if lub else "LB only")
            ax.axvspan(1e-4, 1e-3, color="0.9")
            ax.set_ylabel(f"{mode}: load / Stokes")
            ax.legend(fontsize=7)
        axes[-1].set_xlabel("gap / d")
        axes[0].set_title("Fig. 1f")
        fig.tight_layout()
        fig.savefig(os.path.join(out, "fig1f.png"), dpi=110)
    except ImportError:
        print("matplotlib not found: no figure")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out/lubrication_check")
