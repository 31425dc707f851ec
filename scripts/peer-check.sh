#!/usr/bin/env bash
# Builds the peer code LAMMPS-LBM-PSM (github.com/timnajuch/LAMMPS-LBM-PSM, `fix lbm-psm`) into
# Debian's LAMMPS 29 Sep 2021 source (`apt-get source lammps`), twice, for comparisons with lbspinner
# (docs/GELATION.md, "Held loads"):
#   released: the peer's src/ as pinned (a7913e3): between LB updates each sphere keeps only the
#             owner's own part of its hydrodynamic load (the ghosts' part reaches it on LB steps only);
#   whole:    the same with scripts/peer/held_loads_whole.patch (comm->reverse_comm_fix restored),
#             so the held load is the sphere's whole load.
# Installed as the peer documents: its src/ files copied into LAMMPS's src/, `make mpi` (mpicxx),
# with the packages GRANULAR (adhesion, lammps-inputs/adhesion.lmp) and DIPOLE (`fix efield` on point
# dipoles gives the active torque). The peer's lubrication pair style (pair_GRM_LBDEM) is tried
# alone first; if it does not compile here, the reason is printed and the build goes on without it.
# Results are cached ($LBSPINNER_PEER_CACHE, default ~/.cache/lbspinner/peer/{released,whole}/lmp).
# The first run takes 10-40 minutes (one full LAMMPS build, then one file for 'whole').
#
#   PEER_SRC=/path/to/LAMMPS-LBM-PSM bash scripts/peer-check.sh   # build (or reuse) both
#   bash scripts/peer-check.sh                                    # reuse a cached build, else skip
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
PEER_COMMIT=a7913e388611314e5c4bfa9cc3e465859c2c5aff   # a7913e3, 2026: the commit the comparisons used
PATCH=$ROOT/scripts/peer/held_loads_whole.patch
CACHE=${LBSPINNER_PEER_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/lbspinner/peer}
JOBS=${JOBS:-2}
say() { echo "peer-check: $*"; }
die() { echo "peer-check: ERROR: $*" >&2; exit 1; }
# a stamp names what a build was made from: the pinned commit (and for whole the patch's contents)
stamp() { if [ "$1" = whole ]; then echo "peer $PEER_COMMIT patch $(sha256sum "$PATCH" | cut -c1-16)"; else echo "peer $PEER_COMMIT"; fi; }
cached() { [ -x "$CACHE/$1/lmp" ] && [ "$(cat "$CACHE/$1/stamp" 2>/dev/null)" = "$(stamp "$1")" ]; }
report() {
  say "released (owner's part held between LB updates): $CACHE/released/lmp"
  say "whole    (whole load held, $(basename "$PATCH")): $CACHE/whole/lmp"
  [ -f "$CACHE/lubrication.txt" ] && say "pair lubricate/GRM/LBDEM: $(cat "$CACHE/lubrication.txt")"
  return 0
}

if cached released && cached whole; then say "reusing the cached builds of LAMMPS-LBM-PSM ${PEER_COMMIT:0:7}"; report; exit 0; fi
if [ -z "${PEER_SRC:-}" ]; then
  say "skipped: set PEER_SRC to a checkout of timnajuch/LAMMPS-LBM-PSM at ${PEER_COMMIT:0:7} (or its unpacked tree) to build the peer into $CACHE"
  exit 0
fi
say "expects LAMMPS-LBM-PSM at ${PEER_COMMIT:0:7} ($PEER_COMMIT)"
[ -f "$PEER_SRC/src/fix_LBM_PSM.cpp" ] || die "PEER_SRC=$PEER_SRC has no src/fix_LBM_PSM.cpp"
if head=$(git -C "$PEER_SRC" rev-parse HEAD 2>/dev/null); then
  [ "$head" = "$PEER_COMMIT" ] || die "PEER_SRC is at $head, expected $PEER_COMMIT (git -C $PEER_SRC checkout ${PEER_COMMIT:0:7})"
  git -C "$PEER_SRC" diff --quiet HEAD -- src || die "PEER_SRC has local changes in src/"
  say "PEER_SRC is a git checkout at ${PEER_COMMIT:0:7}"
else
  say "PEER_SRC is not a git checkout: assuming it is ${PEER_COMMIT:0:7} (the patch is checked against it)"
fi
patch -p1 --dry-run -s -d "$PEER_SRC" <"$PATCH" >/dev/null \
  || die "$(basename "$PATCH") does not apply to $PEER_SRC (not ${PEER_COMMIT:0:7}?)"
command -v mpicxx >/dev/null || die "MPI compiler wrapper missing: apt-get install libopenmpi-dev"

# --- Debian's LAMMPS source: plugin-check.sh's cached copy, ours, or apt-get source ----------
source "$ROOT/scripts/lammps-source.sh"
fetch_source() { lammps_source "$CACHE/src" "${LBSPINNER_LAMMPS_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/lbspinner/lammps-plugin}/src"; }
SRC=$(fetch_source)
version=$(sed -n 's/.*LAMMPS_VERSION "\(.*\)"/\1/p' "$SRC/src/version.h")
[ "$version" = "29 Sep 2021" ] || die "$SRC is LAMMPS $version, expected 29 Sep 2021"
say "LAMMPS source: $SRC ($version)"

# flags: Makefile.mpi's without -g; C++17 for the peer's in-class static constexpr arrays
MAKEVARS=(CCFLAGS="-O3 -std=c++17" LINKFLAGS="-O3 -std=c++17")

# --- released: a fresh copy of LAMMPS's src/, packages, the peer's files, make mpi ------------
build_released() {
  local dir=$CACHE/released tree=$CACHE/released/lammps t0=$SECONDS
  rm -rf "$dir"; mkdir -p "$tree"
  cp -a "$SRC/src" "$tree/src"
  (cd "$tree/src" && make -s yes-granular yes-dipole >"$dir/packages.log" 2>&1) \
    || { cat "$dir/packages.log"; die "make yes-granular yes-dipole failed"; }
  local f
  for f in "$PEER_SRC"/src/*.cpp "$PEER_SRC"/src/*.h; do
    case $(basename "$f") in pair_GRM_LBDEM.*) ;; *) cp "$f" "$tree/src/";; esac
  done
  # the lubrication pair style alone, with the flags of the build
  cp "$PEER_SRC"/src/pair_GRM_LBDEM.{cpp,h} "$tree/src/"
  if (cd "$tree/src" && mpicxx -O0 -std=c++17 -fsyntax-only -DLAMMPS_GZIP -DLAMMPS_MEMALIGN=64 \
        -DOMPI_SKIP_MPICXX=1 pair_GRM_LBDEM.cpp) >"$dir/pair_GRM_LBDEM.log" 2>&1; then
    echo "built (pair_style lubricate/GRM/LBDEM available)" >"$CACHE/lubrication.txt"
  else
    rm -f "$tree/src"/pair_GRM_LBDEM.{cpp,h}
    { printf 'not built: does not compile against LAMMPS 29 Sep 2021 (it uses a later LAMMPS API): '
      grep -o "error: .*" "$dir/pair_GRM_LBDEM.log" | sort -u | head -n 4 | paste -sd ';' -
      echo " (log: $dir/pair_GRM_LBDEM.log)"; } | tr -d '\n' >"$CACHE/lubrication.txt"
  fi
  say "pair lubricate/GRM/LBDEM: $(cat "$CACHE/lubrication.txt")"
  say "building LAMMPS + GRANULAR + DIPOLE + lbm-psm in $tree/src (make mpi, nice -n 19, -j$JOBS; log: $dir/build.log)"
  (cd "$tree/src" && nice -n 19 make -j"$JOBS" mpi "${MAKEVARS[@]}") >"$dir/build.log" 2>&1 \
    || { grep -m5 -B2 -A5 "error" "$dir/build.log" || tail -n 30 "$dir/build.log"; die "released build failed (log: $dir/build.log)"; }
  ln -sf lammps/src/lmp_mpi "$dir/lmp"
  stamp released >"$dir/stamp"
  say "released built in $((SECONDS - t0)) s"
}

# --- whole: a copy of the released tree, the patch, an incremental make (one file) --------------
build_whole() {
  local dir=$CACHE/whole t0=$SECONDS
  rm -rf "$dir"; mkdir -p "$dir"
  cp -a "$CACHE/released/lammps" "$dir/lammps"
  rm -f "$dir/lammps/src/lmp_mpi"
  patch -p1 -d "$dir/lammps" <"$PATCH" >"$dir/patch.log" 2>&1 || { cat "$dir/patch.log"; die "patch failed"; }
  say "building whole (patched src/fix_LBM_PSM.cpp, incremental; log: $dir/build.log)"
  (cd "$dir/lammps/src" && nice -n 19 make -j"$JOBS" mpi "${MAKEVARS[@]}") >"$dir/build.log" 2>&1 \
    || { tail -n 30 "$dir/build.log"; die "whole build failed (log: $dir/build.log)"; }
  grep -q 'fix_LBM_PSM.cpp' "$dir/build.log" || die "the whole build did not recompile fix_LBM_PSM.cpp"
  ln -sf lammps/src/lmp_mpi "$dir/lmp"
  stamp whole >"$dir/stamp"
  say "whole built in $((SECONDS - t0)) s"
}

cached released || build_released
cached whole || build_whole
for b in released whole; do
  help=$("$CACHE/$b/lmp" -h) || die "$CACHE/$b/lmp -h failed"
  for style in lbm-psm lbm-psm-bc efield setforce; do
    grep -qw -- "$style" <<<"$help" || die "$CACHE/$b/lmp has no fix $style"
  done
  grep -qw dipole <<<"$help" || die "$CACHE/$b/lmp has no atom_style dipole"
  grep -qw granular <<<"$help" || die "$CACHE/$b/lmp has no pair_style granular"
done
report
