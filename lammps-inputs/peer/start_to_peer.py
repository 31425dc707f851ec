#!/usr/bin/python3
"""Turn a spinner-gel start (start.data of lammps-inputs/start.lmp: atom_style sphere, box
0..L x 0..L x 0..h, slit normal z) into a start for LAMMPS-LBM-PSM, whose walls
(fix lbm-psm-bc channel) are normal to y: atom_style hybrid sphere dipole, box 0..L x 0..h x 0..L.

The map is the proper rotation about x by -90 degrees, shifted back into the box:
    (x, y, z) -> (X, Y, Z) = (x, z, L - y)      vectors (vx, vy, vz) -> (vx, vz, -vy)
(not a y/z swap: that is a reflection and would turn a clockwise spinner counter-clockwise).
e_z -> e_Y, so the active torque along -z is one along -Y. Dipole moments and charges are
written as 0 (spinner_gel_peer.in sets them); image flags follow the unwrapped positions.

    /usr/bin/python3 lammps-inputs/peer/start_to_peer.py START.data PEER.data
"""
import math
import sys


def sections(lines):
    """Header lines and {section name: [data lines]} of a LAMMPS data file."""
    names = ("Atoms", "Velocities", "Masses", "Pair Coeffs", "Bonds")
    header, out, cur = [], {}, None
    for raw in lines[1:]:
        line = raw.split("#")[0].strip()
        word = raw.strip().split("#")[0].strip()
        if word in names:
            cur = word
            out[cur] = []
            continue
        if not line:
            continue
        (out[cur] if cur else header).append(line)
    return header, out


def main(src, dst):
    with open(src) as f:
        lines = f.read().splitlines()
    header, sec = sections(lines)
    box = {}
    for h in header:
        w = h.split()
        if len(w) == 4 and w[2].endswith("lo"):
            box[w[2][0]] = (float(w[0]), float(w[1]))
        if len(w) >= 2 and w[1] == "atoms":
            n = int(w[0])
    (x0, x1), (y0, y1), (z0, z1) = box["x"], box["y"], box["z"]
    assert x0 == 0 and y0 == 0 and z0 == 0, "expected a box starting at the origin"
    L, h = x1, z1
    assert abs(y1 - L) < 1e-12, "expected a square L x L x h box"
    atoms = sec["Atoms"]
    assert len(atoms) == n, f"{len(atoms)} atom lines for {n} atoms"
    out = [f"LAMMPS-LBM-PSM start from {src} by start_to_peer.py: (x, y, z) -> (x, z, L - y)", "",
           f"{n} atoms", "1 atom types", "",
           f"0 {L!r} xlo xhi", f"0 {h!r} ylo yhi", f"0 {L!r} zlo zhi", "",
           "Atoms # hybrid", ""]
    for a in atoms:
        # atom_style sphere: id type diameter density x y z [ix iy iz]
        w = a.split()
        i, t, d, rho = w[0], w[1], w[2], w[3]
        x, y, z = map(float, w[4:7])
        ix, iy, iz = (map(int, w[7:10]) if len(w) >= 10 else (0, 0, 0))
        assert iz == 0, "the slit normal z is not periodic"
        Zu = L - (y + iy * L)          # unwrapped Z
        iZ = math.floor(Zu / L)
        Z = Zu - iZ * L
        if Z >= L:                      # rounding at the upper edge
            Z, iZ = Z - L, iZ + 1
        # hybrid sphere dipole: id type x y z diameter density q mux muy muz ix iy iz
        out.append(f"{i} {t} {x!r} {z!r} {Z!r} {d} {rho} 0 0 0 0 {ix} 0 {iZ}")
    if "Velocities" in sec:
        out += ["", "Velocities", ""]
        for v in sec["Velocities"]:
            # sphere: id vx vy vz wx wy wz (hybrid sphere dipole: the same)
            w = v.split()
            vx, vy, vz, wx, wy, wz = map(float, w[1:7])
            out.append(f"{w[0]} {vx!r} {vz!r} {-vy!r} {wx!r} {wz!r} {-wy!r}")
    with open(dst, "w") as f:
        f.write("\n".join(out) + "\n")
    print(f"start_to_peer: {n} atoms, L = {L}, h = {h}: {src} -> {dst}")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
