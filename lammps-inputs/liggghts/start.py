#!/usr/bin/python3
"""One start for both codes: N spheres (d = 1, density 10) at area fraction phi in a monolayer at
z = 0.5 in an L x L x 3 box (periodic in x, y), placed by random sequential addition with every
surface gap > gap_min (no bond at the start), with random in-plane velocities (each component
normal, sigma = v_sigma) and no spin. Writes a LAMMPS data file (atom_style sphere) that LIGGGHTS
3.8 and lmp_spinner both read.

usage: start.py FILE [N phi seed v_sigma gap_min]
"""
import math
import sys

import numpy as np


def main():
    path = sys.argv[1]
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 400
    phi = float(sys.argv[3]) if len(sys.argv) > 3 else 0.4
    seed = int(sys.argv[4]) if len(sys.argv) > 4 else 12345
    v_sigma = float(sys.argv[5]) if len(sys.argv) > 5 else 1.0
    gap_min = float(sys.argv[6]) if len(sys.argv) > 6 else 0.05
    if not (n > 0 and 0 < phi < 0.5):
        sys.exit(f"start.py: need N > 0 and 0 < phi < 0.5 (random sequential addition), got N = {n}, phi = {phi}")
    L = math.sqrt(n * math.pi / (4 * phi))
    rng = np.random.default_rng(seed)
    pos = np.empty((n, 2))
    placed, tries = 0, 0
    dmin2 = (1.0 + gap_min) ** 2
    while placed < n:
        tries += 1
        if tries > 1000 * n:
            sys.exit(f"start.py: could not place {n} spheres at phi = {phi} with gaps > {gap_min}")
        p = rng.uniform(0, L, 2)
        d = pos[:placed] - p
        d -= L * np.round(d / L)
        if placed == 0 or np.min(np.einsum("ij,ij->i", d, d)) > dmin2:
            pos[placed] = p
            placed += 1
    vel = rng.normal(0.0, v_sigma, (n, 2))
    vel -= vel.mean(axis=0)  # no net drift
    with open(path, "w") as f:
        f.write(f"dry aggregation start: N {n} phi {phi} L {L:.10f} seed {seed} v_sigma {v_sigma} (start.py)\n\n")
        f.write(f"{n} atoms\n1 atom types\n\n0 {L:.17g} xlo xhi\n0 {L:.17g} ylo yhi\n0 3 zlo zhi\n\nAtoms\n\n")
        for i, (x, y) in enumerate(pos, 1):
            f.write(f"{i} 1 1 10 {x:.17g} {y:.17g} 0.5\n")
        f.write("\nVelocities\n\n")
        for i, (vx, vy) in enumerate(vel, 1):
            f.write(f"{i} {vx:.17g} {vy:.17g} 0 0 0 0\n")
    print(f"start.py: {n} spheres, phi = {phi}, L = {L:.4f}, seed {seed} -> {path}")


if __name__ == "__main__":
    main()
