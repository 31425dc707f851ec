"""Reads out/adhesion_check/*.log (lammps-inputs/adhesion_check.sh): for each design and load the
net normal force at rest and the sliding force's plateau, against the paper's mu (F_n + k zeta_a)."""
import glob
import math
import os
import re
import sys

K, ZA, MU, D = 1e5, 0.01, 1.0, 1.0
FPO = K * ZA


def tables(path):
    rows, inside, out = [], False, []
    for line in open(path):
        t = line.split()
        if t[:1] == ["Step"]:
            inside, rows = True, []
        elif t[:2] == ["Loop", "time"]:
            inside = False
            out.append(rows)
        elif inside:
            try:
                rows.append([float(x) for x in t])
            except ValueError:
                pass
    return out


def main(outdir):
    print("| design | load F_n / k zeta_a | net normal force at rest / k zeta_a | sliding plateau / k zeta_a "
          "| paper mu (F_n + k zeta_a) / k zeta_a, F_n at that moment | difference |")
    print("|---|---|---|---|---|---|")
    for design in ("shifted", "hooke", "dmt"):
        logs = glob.glob(os.path.join(outdir, f"{design}_load*.log"))
        for path in sorted(logs, key=lambda p: float(re.search(r"load(-?[0-9.]+)\.log", p).group(1))):
            load = float(re.search(r"load(-?[0-9.]+)\.log", path).group(1))
            t = tables(path)
            if len(t) < 2:
                print(f"| {design} | {load} | run failed: see {path} | | | |")
                continue
            rest = t[0][0]
            fn_rest = rest[3] / FPO  # along n = +x: positive repulsive
            # the largest sliding force, and the paper's limit with the net normal force of that moment
            plateau, paper = 0.0, MU * (load + 1.0)
            for step, dx, dy, fx, fy in t[1]:
                r = math.hypot(dx, dy)
                nx, ny = dx / r, dy / r
                fn = fx * nx + fy * ny
                ft = math.hypot(fx - fn * nx, fy - fn * ny)
                if ft > plateau:
                    plateau, paper = ft, MU * (fn + FPO) / FPO
            if plateau < 1e-6 * FPO:  # no granular contact: no friction at all
                plateau, paper = 0.0, MU * (load + 1.0)
            print(f"| {design} | {load:+.1f} | {fn_rest:+.4f} | {plateau / FPO:.4f} | {paper:.4f} "
                  f"| {plateau / FPO - paper:+.4f} |")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out/adhesion_check")
