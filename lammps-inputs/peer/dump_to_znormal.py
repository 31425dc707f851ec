#!/usr/bin/python3
"""Turn the dump of spinner_gel_peer.in (LAMMPS-LBM-PSM, slit normal y) into a particles.dump in
spinner_gel.in's frame and format (slit normal z), which spinner-analysis reads as it is.

The columns were already mapped back by atom-style variables in the input (v_x = X,
v_y = L - Z wrapped into [0, L), v_z = Y, v_vy = -VZ, v_omegaz = omegaY, ...); here only
    ITEM: ATOMS id type v_x v_y ...   ->  ITEM: ATOMS id type x y ...   (the v_ prefixes go)
    ITEM: BOX BOUNDS X / Y / Z rows   ->  rows X / Z / Y                 (y = L - Z spans Z's range)
change; every other line is copied.

    /usr/bin/python3 lammps-inputs/peer/dump_to_znormal.py PEER.dump particles.dump
"""
import sys


def main(src, dst):
    frames = 0
    with open(src) as f, open(dst, "w") as out:
        lines = iter(f)
        for line in lines:
            if line.startswith("ITEM: BOX BOUNDS"):
                flags = line.split()[3:]
                rows = [next(lines) for _ in range(3)]
                if len(flags) == 3:
                    flags = [flags[0], flags[2], flags[1]]
                out.write(" ".join(["ITEM: BOX BOUNDS"] + flags) + "\n")
                out.writelines([rows[0], rows[2], rows[1]])
            elif line.startswith("ITEM: ATOMS"):
                cols = [c[2:] if c.startswith("v_") else c for c in line.split()[2:]]
                out.write(" ".join(["ITEM: ATOMS"] + cols) + "\n")
                frames += 1
            else:
                out.write(line)
    print(f"dump_to_znormal: {frames} frames: {src} -> {dst}")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
