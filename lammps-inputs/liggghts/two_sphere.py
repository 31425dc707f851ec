#!/usr/bin/python3
"""Two-sphere contact curves of LIGGGHTS 3.8 and lmp_spinner side by side (docs/LIGGGHTS.md).

usage: two_sphere.py RUNDIR [k zeta_a mu mu_roll]
Reads RUNDIR/<run>_<case>[_<load>].log written by compare.sh for the runs
  liggghts      LIGGGHTS, pair gran hooke/stiffness 2k + soft (two_sphere.in, model soft)
  lammps_soft   lmp_spinner, the same construction with granular + soft
  adhesion      lmp_spinner, the project's lammps-inputs/adhesion.lmp
and writes RUNDIR/two_sphere.csv, two_sphere.md and two_sphere_{normal,slide,roll}.png.
Exit status 1 if a comparison stated to agree is outside its tolerance.
"""
import math
import sys

import numpy as np

RUNS = ("liggghts", "lammps_soft", "adhesion")
LABEL = {"liggghts": "LIGGGHTS gran+soft", "lammps_soft": "lmp_spinner granular+soft",
         "adhesion": "lmp_spinner adhesion.lmp"}
SLIDE_LOADS = ("0", "0.5", "-0.5")
ROLL_LOADS = ("0", "0.5")
# thermo columns of two_sphere.in
STEP, DX, DY, FX2, FY2, TZ1, TZ2 = range(7)
R_EFF = 0.25  # d/4 for two spheres of diameter 1


def thermo(path):
    """Rows of every thermo table in a LAMMPS/LIGGGHTS log."""
    out, inside = [], False
    with open(path) as f:
        for line in f:
            t = line.split()
            if t and t[0] == "Step":
                inside = True
                continue
            if line.startswith("Loop time"):
                inside = False
                continue
            if inside and t:
                try:
                    out.append([float(x) for x in t])
                except ValueError:
                    pass
    if not out:
        sys.exit(f"two_sphere.py: no thermo rows in {path}")
    return np.array(out)


def main():
    rundir = sys.argv[1]
    k, za, mu, mur = (float(x) for x in (sys.argv[2:6] if len(sys.argv) >= 6 else (1e5, 0.01, 1.0, 1.0)))
    fpo = k * za
    rc = 1.0 + za
    A = -k * rc * rc / math.pi**2

    def log(run, case, load=None):
        return thermo(f"{rundir}/{run}_{case}" + (f"_{load}" if load is not None else "") + ".log")

    rows = []  # (quantity, paper, adhesion, lammps_soft, liggghts, tol, verdict)
    failed = []

    def add(quantity, paper, vals, tol=None, pair=None, note=""):
        """vals: dict run -> value. pair: (run_a, run_b) whose difference must be <= tol."""
        verdict = note
        if tol is not None and pair is not None:
            diff = abs(vals[pair[0]] - vals[pair[1]])
            ok = diff <= tol
            verdict = f"{'agree' if ok else 'DIFFER'}: {pair[0]} - {pair[1]} = {diff:.2e} (tol {tol:.0e})" + (
                f"; {note}" if note else "")
            if not ok:
                failed.append(quantity)
        rows.append((quantity, paper, vals["adhesion"], vals["lammps_soft"], vals["liggghts"], verdict))

    # ---------------------------------------------------------------- normal force across the well
    normal = {}
    for r in RUNS:
        a = log(r, "normal")
        normal[r] = a[np.argsort(a[:, DX], kind="stable")]
    g = normal["liggghts"][:, DX] - 1.0
    for r in RUNS:
        assert np.allclose(normal[r][:, DX] - 1.0, g, atol=1e-12), f"{r}: gaps differ"
    F = {r: normal[r][:, FX2] for r in RUNS}  # on sphere 2 along +x: positive repulsive
    # the formula of the LIGGGHTS construction: hooke 2k in overlap + soft (A pi/rc) sin(pi r/rc)
    r_ = 1.0 + g
    f_soft = np.where(r_ < rc, 2 * k * np.maximum(-g, 0) + A * math.pi / rc * np.sin(math.pi * r_ / rc), 0.0)
    code_diff = np.max(np.abs(F["liggghts"] - F["lammps_soft"])) / fpo
    form_diff = np.max(np.abs(F["liggghts"] - f_soft)) / fpo
    contact = g < -1e-12
    # predicted deviation from the project's contact branch: soft's sin(x) vs x, x = pi (zeta_a - g)/rc
    x = math.pi * (za - g) / rc
    pred = k * (za - g) * (1 - np.sin(x) / x)
    dev_contact = np.max(np.abs((F["liggghts"] - F["adhesion"] - pred)[contact])) / fpo
    add("normal force, all gaps: max abs(F - F_lammps_soft) / k zeta_a", "", {"adhesion": float("nan"),
        "lammps_soft": 0.0, "liggghts": code_diff}, 1e-9, ("liggghts", "lammps_soft"), "the same model in both codes")
    rows.append(("normal force, all gaps: max abs(F_liggghts - 2k delta - (A pi/rc) sin(pi r/rc)) / k zeta_a", "", "",
                 "", form_diff, "agree" if form_diff <= 1e-9 else "DIFFER"))
    if form_diff > 1e-9:
        failed.append("LIGGGHTS formula")
    rows.append(("contact branch g < 0: max abs(F_liggghts - F_adhesion - k (zeta_a - g)(1 - sin x / x)) / k zeta_a",
                 "", "", "", dev_contact,
                 ("agree" if dev_contact <= 1e-6 else "DIFFER") +
                 f": the difference is soft's sin x vs x (x = pi (zeta_a - g)/rc), {np.max(pred[contact]) / fpo:.2e}"
                 f" k zeta_a at g = {g[contact].min() / za:.2f} zeta_a, {pred[np.argmin(np.abs(g + za))] / fpo:.2e}"
                 f" at the rest overlap"))
    if dev_contact > 1e-6:
        failed.append("contact branch")
    capture = (g > 1e-12) & (g < za * (1 - 1e-9))
    cap = {r: np.max(np.abs(F[r][capture] - (-k * g[capture]))) / fpo for r in RUNS}
    add("capture range 0 < g < zeta_a: max abs(F + k g) / k zeta_a (paper: -k g)", 0.0, cap,
        note="explained: soft's attraction is -k (zeta_a - g), the paper's profile mirrored about zeta_a/2; "
             "adhesion.lmp is -k g (its first table interval smears the step at contact)")
    pull = {r: -np.min(F[r]) / fpo for r in RUNS}
    add("pull-off force (largest attraction) / k zeta_a", 1.0, pull, 1e-3, ("liggghts", "adhesion"),
        "liggghts at contact, adhesion.lmp in overlap; soft's sin x at x = pi zeta_a/rc")
    rng = {}
    for r in RUNS:
        nz = g[np.abs(F[r]) > 1e-9 * fpo]
        rng[r] = nz.max() / za
    add("range: largest sampled gap with a force / zeta_a (samples to 0.999)", 1.0, rng, 1e-9,
        ("liggghts", "adhesion"))
    rest = {}
    for r in RUNS:
        s = np.where(contact[:-1] & (np.sign(F[r][:-1]) != np.sign(F[r][1:])))[0]
        i = s[0]
        rest[r] = -(g[i] - F[r][i] * (g[i + 1] - g[i]) / (F[r][i + 1] - F[r][i])) / za
    add("rest overlap (F = 0 in contact) / zeta_a (paper: 0, rest at contact)", 0.0, rest, 2e-3,
        ("liggghts", "adhesion"), "both shift the paper's contact branch inward by zeta_a")
    stiff = {}
    for r in RUNS:
        i1, i2 = np.argmin(np.abs(g + 2 * za)), np.argmin(np.abs(g + 0.5 * za))
        stiff[r] = (F[r][i1] - F[r][i2]) / (g[i2] - g[i1]) / k
    add("contact stiffness dF/d delta between 0.5 and 2 zeta_a overlap / k", 1.0, stiff, 5e-3,
        ("liggghts", "adhesion"), "soft's cubic term")

    # ---------------------------------------------------------------- sliding
    slide = {}
    for load in SLIDE_LOADS:
        d0 = za * (1 + float(load))
        per = {}
        for r in RUNS:
            a = log(r, "slide", load)
            dx, dy = a[1:, DX], a[1:, DY]
            rr = np.hypot(dx, dy)
            nx, ny = dx / rr, dy / rr
            fx, fy = a[1:, FX2], a[1:, FY2]
            fn = fx * nx + fy * ny
            ft = np.hypot(fx - fn * nx, fy - fn * ny)
            xi = (1 - d0) * np.arcsinh(dy / (1 - d0))  # tangential path length
            per[r] = (xi, ft, rr)
        slide[load] = per
        # paper: min(mu (F_n + k zeta_a), k xi) with the project's F_n = k (delta - zeta_a): mu k delta
        xi, ft, rr = per["adhesion"]
        paper = np.minimum(mu * k * (1 - rr), k * xi)
        dev = {r: np.max(np.abs(per[r][1] - paper)) / fpo for r in RUNS}
        add(f"sliding, load {load} k zeta_a: max abs(F_t - min(mu (F_n + k zeta_a), k xi)) / k zeta_a", 0.0, dev, 1e-6,
            ("liggghts", "adhesion"), "tangential history vs linear_history: spring rotation")
        lim = {r: np.max(per[r][1]) / fpo for r in RUNS}
        add(f"sliding, load {load}: largest F_t / k zeta_a (paper mu (1 + load) at the start)",
            mu * (1 + float(load)), lim, 1e-6, ("liggghts", "adhesion"),
            "the limit mu k delta falls as the separation grows while sliding")

    # ---------------------------------------------------------------- rolling
    roll = {}
    for load in ROLL_LOADS:
        d0 = za * (1 + float(load))
        per = {}
        for r in RUNS:
            a = log(r, "roll", load)
            theta = 2 * 0.06 * 1e-4 * a[:, STEP]
            per[r] = (theta, -a[:, TZ1])
        roll[load] = per
        theta = per["adhesion"][0]
        paper = np.minimum(R_EFF * mur * k * d0, k * R_EFF**2 * theta)
        limit = R_EFF * mur * k * d0
        dev = {r: np.max(np.abs(per[r][1] - paper)) / limit for r in RUNS}
        add(f"rolling, load {load}: max abs(T - min(R mu_r (F_n + k zeta_a), k R^2 theta)) / limit", 0.0, dev, 1e-9,
            ("liggghts", "adhesion"), "epsd2 (incremental) vs sds (total), R = R_eff = d/4 in both")

    # ---------------------------------------------------------------- outputs
    with open(f"{rundir}/two_sphere.csv", "w") as f:
        f.write("quantity,paper,adhesion_lmp,lammps_soft,liggghts,verdict\n")
        for q, p, a, b, c, v in rows:
            f.write(",".join(['"' + q + '"'] + [fmt(x) for x in (p, a, b, c)] + ['"' + v + '"']) + "\n")
    with open(f"{rundir}/two_sphere.md", "w") as f:
        f.write(f"k = {k:g}, zeta_a = {za:g}, mu = {mu:g}, mu_roll = {mur:g}; forces in k zeta_a\n\n")
        f.write("| quantity | paper | lmp_spinner adhesion.lmp | lmp_spinner granular+soft | LIGGGHTS gran+soft "
                "| verdict |\n|---|---|---|---|---|---|\n")
        for q, p, a, b, c, v in rows:
            f.write(f"| {q} | {fmt(p)} | {fmt(a)} | {fmt(b)} | {fmt(c)} | {v} |\n")
    plots(rundir, k, za, g, F, slide, roll)
    print(open(f"{rundir}/two_sphere.md").read())
    if failed:
        print("two_sphere.py: outside tolerance: " + "; ".join(failed))
        sys.exit(1)


def fmt(x):
    if isinstance(x, str):
        return x
    if x != x:
        return ""
    return f"{x:.6g}" if abs(x) >= 1e-3 or x == 0 else f"{x:.3e}"


def plots(rundir, k, za, g, F, slide, roll):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fpo = k * za
    style = {"adhesion": dict(lw=2.5, color="C0"), "lammps_soft": dict(lw=1.5, ls="--", color="C1"),
             "liggghts": dict(lw=0, marker="o", ms=3, color="C3")}
    fig, ax = plt.subplots(figsize=(6, 4))
    gg = np.linspace(g.min(), g.max(), 2001)
    ax.plot(gg / za, np.where(gg <= za, -k * gg, 0) / fpo, color="k", lw=1, label="paper: -k g, 0 beyond zeta_a")
    for r in ("adhesion", "lammps_soft", "liggghts"):
        ax.plot(g / za, F[r] / fpo, label=LABEL[r], **style[r])
    ax.set_xlabel("surface gap g / zeta_a")
    ax.set_ylabel("normal force / k zeta_a (repulsive > 0)")
    ax.axhline(0, color="grey", lw=0.5)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(f"{rundir}/two_sphere_normal.png", dpi=120)
    plt.close(fig)
    for name, data, xl, yl in (("slide", slide, "tangential displacement xi / zeta_a", "F_t / k zeta_a"),
                               ("roll", roll, "rolling angle theta", "torque / (R_eff k zeta_a)")):
        fig, ax = plt.subplots(figsize=(6, 4))
        for j, (load, per) in enumerate(data.items()):
            for r in RUNS:
                xx, yy = per[r][0], per[r][1]
                sc = fpo if name == "slide" else R_EFF * fpo
                kw = dict(style[r])
                kw["color"] = f"C{j}"
                ax.plot(xx / (za if name == "slide" else 1), yy / sc,
                        label=f"{LABEL[r]}, load {load}" if r != "lammps_soft" else None, **kw)
        ax.set_xlabel(xl)
        ax.set_ylabel(yl)
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(f"{rundir}/two_sphere_{name}.png", dpi=120)
        plt.close(fig)


if __name__ == "__main__":
    main()
