#!/usr/bin/env python3
"""Analysis of the lubrication check (paper Fig. 1f): the load on the driven sphere against the
surface gap, lattice only and with corrections, against a reference in the same geometry.

Theory (unbounded fluid): the near-contact resistance functions of two equal spheres (Jeffrey &
Onishi 1984, as corrected by Townsend 2018), xi = h/a, l = ln(1/xi):
  normal:   F = 6 pi eta a U X^A_11,  X^A_11 = 1/(4 xi) + (9/40) l + 0.9954 + (3/112) xi l
  sliding:  F = 6 pi eta a U Y^A_11,  Y^A_11 = (1/6) l + 0.9983
  rotation: T = 8 pi eta a^3 W Y^C_11, Y^C_11 = (1/5) l + 0.7028 + (47/250) xi l
Unbounded two-sphere value: the larger of these and of the far-field series (below).
Fair reference (the same box, the same motion and time): theory + E, E the single sphere's
measured excess over Stokes (load / Stokes - 1) with the same motion in the same box, run
alone (single_*.log): the walls, the periodic images, the co-moving fluid, the start-up
transient and the PSM sphere's own hydrodynamic size, which the unbounded theory leaves out.
For the normal mode E is taken at the same time of the approach.

Usage: lubrication_check.py OUTDIR [TAG ...]   (TAG: runs with corrections; default: all found)
Writes fig1f.png, fig1f.csv into OUTDIR and prints the table.
"""
import glob
import math
import os
import sys

import numpy as np

ETA, A, U_NORMAL, U_SLIDE, W = 1.0, 0.5, 0.02, 0.005, 0.04
INNER, OUTER = 0.001, 0.25  # cutoffs / d
SCALE = {"normal": 6 * math.pi * ETA * A * U_NORMAL, "sliding": 6 * math.pi * ETA * A * U_SLIDE,
         "rotation": 8 * math.pi * ETA * A**3 * W}
COLUMN = {"normal": 2, "sliding": 3, "rotation": 4}  # thermo: step g fx fy tz
RESULT_KEY = {"sliding": "fy", "rotation": "tz"}
MODES = ("normal", "sliding", "rotation")
# outer cutoffs per mode (d) of the corrected variants lubrication_check.sh runs
CUTOFFS = {"lub1": {"normal": 0.25, "sliding": 0.25, "rotation": 0.25},
           "tangential": {"normal": 0.25, "sliding": 0.075, "rotation": 0.05}}
SLIDE_SHIFT = U_SLIDE * 8000 * 3.75e-4  # sphere 1's displacement in a sliding run (steps * dt)


def xa(xi):
    l = np.log(1 / xi)
    return 1 / (4 * xi) + 9 / 40 * l + 0.9954 + 3 / 112 * xi * l


def ya(xi):
    return np.log(1 / xi) / 6 + 0.9983


def yc(xi):
    l = np.log(1 / xi)
    return l / 5 + 0.7028 + 47 / 250 * xi * l


NEAR = {"normal": xa, "sliding": ya, "rotation": yc}

# Far-field series of the same functions (Jeffrey & Onishi 1984, eq. 3.16 and kin), equal
# spheres: F_11 = sum_k f_2k (2 s)^-2k, s = r/a = 2 + xi, with f_2k(lambda = 1) summed from
# the lambda polynomials of their recurrence (as tabulated in K. Ichiki's libstokes) to k = 6. All terms are positive, so the partial sum is a lower
# bound of the exact value; it converges slowly as s -> 2 (ratio ~ 4 / s^2).
FAR = {"normal": (1, 9, 93, 1197, 19821, 320173, 4918189),
       "sliding": (1, 2.25, 29.0625, 230.390625, 2226.62890625, 32889.478, 496731.34),
       "rotation": (1, 0, 12, 283, 2988.75, 31984.6875, 449904.55)}


def far(mode, xi):
    t = 1 / (2 * (2 + np.asarray(xi))) ** 2
    return sum(c * t**k for k, c in enumerate(FAR[mode]))


def exact_estimate(mode):
    """The two-sphere function in an unbounded fluid: the larger of the near-contact form
    (asymptotic, low away from contact: Y^C near form 0.906 at xi = 0.5, below the single
    sphere's 1) and the far-field partial sum (a lower bound, poor near contact)."""
    return lambda xi: np.maximum(NEAR[mode](np.asarray(xi)), far(mode, xi))


THEORY = {m: exact_estimate(m) for m in NEAR}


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


def approach(log):
    """Normal mode: (gap, load / Stokes) along the approach, start-up (first 0.05 d) skipped."""
    rows = thermo(log)
    rows = rows[rows[:, 0] > 0]
    rows = rows[rows[:, 1] < rows[0, 1] - 0.05]
    rows = rows[np.argsort(rows[:, 1])]
    return rows[:, 1], -rows[:, 2] / SCALE["normal"]


def sweep(out, mode, name):
    pts = []
    for log in glob.glob(os.path.join(out, f"{mode}_{name}_gap*.log")):
        r = result(log)
        pts.append((float(r["gap"]), -float(r[RESULT_KEY[mode]]) / SCALE[mode]))
    pts.sort()
    return np.array([p[0] for p in pts]), np.array([p[1] for p in pts])


def load(out, mode, name):
    if mode == "normal":
        return approach(os.path.join(out, f"normal_{name}.log"))
    return sweep(out, mode, name)


def excess(out, mode):
    """The single sphere's load / Stokes - 1 in the same box: a function of the gap the pair
    would have at that time (normal), or a constant (sliding, rotation)."""
    if mode == "normal":
        g, v = approach(os.path.join(out, "single_normal.log"))
        return lambda gap: np.interp(gap, g, v) - 1
    r = result(os.path.join(out, f"single_{mode}.log"))
    e = -float(r[RESULT_KEY[mode]]) / SCALE[mode] - 1
    return lambda gap: e + 0 * np.asarray(gap)


def separation(mode, gap):
    """Sliding: at the end of a run sphere 1 is SLIDE_SHIFT off the line of centres it started
    on, so n_y^2 = (SLIDE_SHIFT / (d + h))^2 of its velocity opens the gap (a squeeze term,
    1.2% of the load at 1e-3 d). Zero for the other modes."""
    return (SLIDE_SHIFT / (2 * A + np.asarray(gap))) ** 2 if mode == "sliding" else 0 * np.asarray(gap)


def reference(out, mode):
    e = excess(out, mode)

    def ref(gap):
        gap = np.asarray(gap)
        ny2 = separation(mode, gap)
        return (THEORY[mode](gap / A) + e(gap)) * (1 - ny2) + THEORY["normal"](gap / A) * ny2

    return ref


def at(g, v, gap):
    return float(np.interp(math.log(gap), np.log(g), v)) if len(g) > 1 else float("nan")


def correction(mode, gap, cut):
    """The fix's correction (src/lubrication/pair.rs) over the Stokes scale, gap held at the
    inner cutoff, zero beyond the mode's cutoff `cut` (lengths in d)."""
    h = np.maximum(gap, INNER)
    v = {"normal": A / 4 * (1 / h - 1 / cut), "sliding": np.log(cut / h) / 6,
         "rotation": np.log(cut / h) / 5}[mode]
    ny2 = separation(mode, gap)
    squeeze = np.where(gap < OUTER, A / 4 * (1 / h - 1 / OUTER), 0.0)
    return np.where(gap < cut, v, 0.0) * (1 - ny2) + squeeze * ny2


def calibrate(out, mode):
    """The outer cutoff (<= dx) that keeps the lattice-only load plus the correction closest to
    the reference from the inner to the outer cutoff (least largest deviation). The drive is
    prescribed, so the corrected load is exactly the lattice-only one plus the correction."""
    g, v = load(out, mode, "lub0")
    inside = (g >= max(INNER, mode_floor(mode) or 0) * 0.999) & (g <= OUTER)
    g, v = g[inside], v[inside]
    ref = reference(out, mode)(g)
    cuts = np.linspace(0.02, OUTER, 47)
    worst = [np.max(np.abs((v + correction(mode, g, c)) / ref - 1)) for c in cuts]
    k = int(np.argmin(worst))
    return cuts[k], worst[k], worst[-1]


def main(out, tags):
    names = ["lub0"] + tags
    data = {(m, n): load(out, m, n) for m in MODES for n in names}
    refs = {m: reference(out, m) for m in MODES}
    with open(os.path.join(out, "fig1f.csv"), "w") as f:
        f.write("mode,run,gap_over_d,load_over_stokes,theory,box_excess,reference\n")
        for (m, n), (g, v) in sorted(data.items()):
            e = excess(out, m)(g)
            for a, b, c in zip(g, v, e):
                f.write(f"{m},{n},{a:.6g},{b:.6g},{THEORY[m](a / A):.6g},{c:.6g},{refs[m](a):.6g}\n")
    print("load / Stokes scale (6 pi eta a U or 8 pi eta a^3 W) on the driven sphere; reference = theory +")
    print("the single sphere's excess over Stokes in the same box and motion (E); dev = run / reference - 1")
    gaps = (0.003, 0.01, 0.03, 0.1, 0.2, 0.25)
    for m in MODES:
        print(f"{m}: E = " + ", ".join(f"{excess(out, m)(x):+.3f}" for x in (0.003, 0.25))
              + " (at 0.003 d, 0.25 d)")
        print("  gap/d   theory  reference  " + "  ".join(f"{n:>16s}" for n in names))
        g0, _ = data[(m, names[0])]
        # the normal approach at the listed gaps; the fixed-gap sweeps at their own gaps (which
        # drift by up to 1e-4 d in a run), not interpolated across the cutoff
        rows = [x for x in gaps if g0.min() * 0.999 <= x <= g0.max()] if m == "normal" else g0[g0 <= 0.31]
        for gap in rows:
            ref = float(refs[m](gap))
            cells = []
            for n in names:
                gn, vn = data[(m, n)]
                v = at(gn, vn, gap) if m == "normal" else float(vn[np.argmin(np.abs(np.log(gn / gap)))])
                cells.append(f"{v:7.3f} ({100 * (v / ref - 1):+5.1f}%)")
            print(f"  {gap:6.4f} {THEORY[m](gap / A):7.3f} {ref:9.3f}  " + "  ".join(cells))
        for n in tags:
            g, v = data[(m, n)]
            inside = (g >= INNER * 0.999) & (g <= OUTER)
            if mode_floor(m) is not None:
                inside &= g >= mode_floor(m)
            dev = v[inside] / refs[m](g[inside]) - 1
            k = np.argmax(np.abs(dev))
            print(f"  {n}: largest |dev| from {max(INNER, mode_floor(m) or 0):g} d to {OUTER:g} d: "
                  f"{100 * dev[k]:+.1f}% at {g[inside][k]:.4f} d")
    print("check: corrected - lattice only = the fix's correction (the drive is prescribed):")
    for n in tags:
        if n not in CUTOFFS:
            continue
        worst = 0.0
        for m in MODES:
            (g0, v0), (g1, v1) = data[(m, "lub0")], data[(m, n)]
            k = min(len(g0), len(g1))
            c = correction(m, g1[:k], CUTOFFS[n][m])
            on = c != 0
            worst = max(worst, np.max(np.abs((v1[:k] - v0[:k])[on] - c[on]) / np.abs(c[on])))
        print(f"  {n}: largest relative difference {worst:.1e}")
    print("calibration (lattice only + correction against the reference, inner to outer cutoff):")
    for m in MODES:
        c, w, w_dx = calibrate(out, m)
        print(f"  {m}: best outer cutoff {c:.3f} d (largest |dev| {100 * w:.1f}%); with dx: {100 * w_dx:.1f}%")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not found: no figure")
        return
    fig, axes = plt.subplots(3, 1, figsize=(4.6, 9.5), sharex=True)
    labels = {"lub0": "LB only", "lub1": "LB + corrections (one cutoff dx)"}
    for ax, m in zip(axes, MODES):
        gg = np.logspace(-3.3, 0, 200)
        ax.loglog(gg, NEAR[m](gg / A), color="0.6", lw=2, label="theory (near contact, unbounded)")
        ax.loglog(gg, THEORY[m](gg / A), color="0.6", lw=1, ls="--", label="max(near form, far series)")
        ax.loglog(gg, refs[m](gg), color="k", lw=1, ls=":", label="theory + single-sphere excess (same box)")
        for n, style in zip(names, ("s--", "o-", "^-", "v-")):
            g, v = data[(m, n)]
            ax.loglog(g, np.abs(v), style, ms=3, lw=1, label=labels.get(n, f"LB + corrections ({n})"))
        ax.axvspan(1e-4 * 5, INNER, color="0.9")
        ax.axvline(OUTER, color="0.8", lw=0.8)
        ax.set_ylabel(f"{m}: load / Stokes")
        ax.legend(fontsize=6)
    axes[-1].set_xlabel("gap / d")
    axes[-1].set_xlim(5e-4, 1.2)
    axes[0].set_title("Fig. 1f: two spheres, d = 4 dx, tau = 0.68")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig1f.png"), dpi=120)


def mode_floor(mode):
    """The normal approach stops at 2.5e-3 d (the run's length)."""
    return 0.0025 if mode == "normal" else None


if __name__ == "__main__":
    OUT = sys.argv[1] if len(sys.argv) > 1 else "out/lubrication_check"
    found = sorted(os.path.basename(p)[len("normal_"):-len(".log")] for p in glob.glob(os.path.join(OUT, "normal_*.log")))
    main(OUT, sys.argv[2:] or [t for t in found if t != "lub0"])
