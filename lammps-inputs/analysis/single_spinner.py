#!/usr/bin/env python3
"""Analysis of the single-spinner runs (paper Fig. 1d-e).

Reads out/single_spinner/<run>/log.lammps (the RESULT line) and the fluid slice at z = 0.5 d,
fits Ta = alpha pi eta d^3 omega through the origin over the h = 3 runs, and bins the in-plane
fluid speed <|v|>/(omega d) over fluid nodes by r/d for each h. Writes alpha_fit.csv,
profiles.csv and fig1de.png (when matplotlib is present) into the output folder.
"""
import glob
import math
import os
import sys

import numpy as np

ETA, D = 1.0, 1.0


def read_result(log):
    for line in open(log):
        if line.startswith("RESULT"):
            words = line.split()
            return {words[i]: float(words[i + 1]) for i in range(1, len(words) - 1, 2)}
    raise SystemExit(f"no RESULT line in {log}")


def read_slice(folder):
    files = sorted(glob.glob(os.path.join(folder, "slice.*.csv")), key=lambda f: int(f.split(".")[-2]))
    if not files:
        raise SystemExit(f"no slice in {folder}")
    data = np.loadtxt(files[-1], delimiter=",", comments="#", skiprows=2)
    return data


def profile(data, centre, omega, edges):
    x, y, ux, uy, eps = data[:, 0], data[:, 1], data[:, 3], data[:, 4], data[:, 8]
    r = np.hypot(x - centre[0], y - centre[1]) / D
    speed = np.hypot(ux, uy) / (abs(omega) * D)
    fluid = eps == 0.0
    mids, means = [], []
    for lo, hi in zip(edges[:-1], edges[1:]):
        sel = fluid & (r >= lo) & (r < hi)
        if sel.any():
            mids.append(0.5 * (lo + hi))
            means.append(speed[sel].mean())
    return np.array(mids), np.array(means)


def main(out):
    runs = sorted(d for d in glob.glob(os.path.join(out, "Ta*_h*")) if os.path.isdir(d))
    results = {os.path.basename(d): read_result(os.path.join(d, "log.lammps")) for d in runs}
    h3 = [r for r in results.values() if r["h"] == 3]
    ta = np.array([r["Ta"] for r in h3])
    om = np.abs([r["omega"] for r in h3])
    alpha = float(np.sum(ta * om) / (math.pi * ETA * D**3 * np.sum(om * om)))
    with open(os.path.join(out, "alpha_fit.csv"), "w") as f:
        f.write("Ta,omega,alpha_single\n")
        for t, w in zip(ta, om):
            f.write(f"{t},{w},{t / (math.pi * ETA * D**3 * w)}\n")
    print(f"alpha (fit through the origin, h = 3 d, {len(h3)} torques): {alpha:.4f}  (paper 1.31, continuum 1.20)")

    edges = np.arange(0.5, 8.01, 0.25)
    curves = {}
    for name, r in sorted(results.items(), key=lambda kv: kv[1]["h"]):
        if abs(r["Ta"] - 0.41) > 1e-9:
            continue
        data = read_slice(os.path.join(out, name))
        lx = data[:, 0].max() + data[:, 0].min()
        mids, means = profile(data, (0.5 * lx, 0.5 * lx), r["omega"], edges)
        curves[int(r["h"])] = (mids, means)
    with open(os.path.join(out, "profiles.csv"), "w") as f:
        f.write("h,r_over_d,speed_over_omega_d,unbounded_0.125_r^-2\n")
        for h, (m, v) in curves.items():
            for a, b in zip(m, v):
                f.write(f"{h},{a},{b},{0.125 / a**2}\n")
    for h, (m, v) in curves.items():
        picks = [1.0, 1.5, 2.0, 3.0, 4.0]
        vals = ", ".join(f"r/d={p}: {np.interp(p, m, v):.4f} (r^-2 law {0.125 / p**2:.4f})" for p in picks)
        print(f"h = {h} d: <|v|>/(omega d) at {vals}")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.6))
        rr = np.linspace(0.6, 8, 100)
        a.loglog(rr, 0.125 / rr**2, color="grey", label=r"$0.125 (r/d)^{-2}$")
        for h, (m, v) in curves.items():
            a.loglog(m, v, "o-", ms=3, label=f"h = {h} d")
        a.set_xlabel("r / d"); a.set_ylabel(r"$\langle|v|\rangle / \omega d$"); a.legend(); a.set_title("Fig. 1d")
        b.plot(om, ta, "o", label="LB")
        ww = np.linspace(0, om.max() * 1.1, 10)
        b.plot(ww, alpha * math.pi * ETA * D**3 * ww, color="grey", label=f"alpha = {alpha:.3f}")
        b.set_xlabel(r"$\omega$"); b.set_ylabel(r"$T_a$"); b.legend(); b.set_title("Fig. 1e")
        fig.tight_layout()
        fig.savefig(os.path.join(out, "fig1de.png"), dpi=120)
    except ImportError:
        print("matplotlib not found: no figure")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out/single_spinner")
