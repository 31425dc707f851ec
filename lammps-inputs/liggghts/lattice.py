#!/usr/bin/python3
"""A fully bonded model gel for the shear test: a triangular lattice of nx x ny spheres (d = 1,
density 10) at z = 0.5 with nearest-neighbour spacing a (default 1 - zeta_a: the bond rest
overlap of both constructions), rows along x, periodic in x (box Lx = nx a), bounded in y with a
margin of 2 d (LIGGGHTS 3.8 cannot run a tilted box, so the strip is sheared by its rows, see
shear.in). Atom ids row by row: the bottom row is 1..nx, the top row (ny-1) nx + 1 .. ny nx.
Central springs of stiffness k on this lattice give the 2D shear modulus G = sqrt(3) k / 4,
independent of a.

usage: lattice.py FILE [nx ny a]   (ny even)

"""
import math
import sys


def main():
    path = sys.argv[1]
    nx = int(sys.argv[2]) if len(sys.argv) > 2 else 20
    ny = int(sys.argv[3]) if len(sys.argv) > 3 else 20
    a = float(sys.argv[4]) if len(sys.argv) > 4 else 0.99
    if nx < 3 or ny < 4 or ny % 2 or not 0.8 < a <= 1.0:
        sys.exit(f"lattice.py: need nx >= 3, ny >= 4 even, 0.8 < a <= 1, got nx = {nx}, ny = {ny}, a = {a}")
    h = a * math.sqrt(3) / 2
    lx, ly = nx * a, (ny - 1) * h + 4.0
    with open(path, "w") as f:
        f.write(f"triangular lattice {nx} x {ny}, spacing {a} (lattice.py)\n\n{nx * ny} atoms\n1 atom types\n\n")
        f.write(f"0 {lx:.17g} xlo xhi\n0 {ly:.17g} ylo yhi\n0 3 zlo zhi\n\nAtoms\n\n")
        i = 0
        for row in range(ny):
            for col in range(nx):
                i += 1
                x = (col + 0.5 * (row % 2) + 0.25) * a
                y = 2.0 + row * h
                f.write(f"{i} 1 1 10 {x:.17g} {y:.17g} 0.5\n")
    print(f"lattice.py: {nx * ny} spheres, a = {a}, box {lx:.6f} x {ly:.6f} -> {path}")


if __name__ == "__main__":
    main()
