#!/usr/bin/env bash
# Proves the plugin path against a real PLUGIN-enabled LAMMPS:
#   1. builds LAMMPS 29 Sep 2021 (Debian's own source package, `apt-get source lammps`) with CMake,
#      PKG_PLUGIN and PKG_GRANULAR, shared libraries, MPI and an RPATH, into a cache directory
#      kept between runs ($LBSPINNER_LAMMPS_CACHE, default ~/.cache/lbspinner/lammps-plugin);
#   2. builds lbspinnerplugin.so against it with cmake/ (LAMMPS_SOURCE_DIR = that source tree);
#   3. runs a short single-spinner input through `plugin load` on 1 and 2 ranks and requires
#      its thermo rows and BITS line (omega, alpha, torque_z to 17 digits) to equal
#      lmp_spinner's character for character.
# The first run takes 10-40 minutes (the LAMMPS build); later runs reuse it.
#
#   bash scripts/plugin-check.sh              # everything
#   bash scripts/plugin-check.sh --lammps     # only step 1 (what tests/plugin.rs then uses)
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
CACHE=${LBSPINNER_LAMMPS_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/lbspinner/lammps-plugin}
JOBS=${JOBS:-2}
STEPS=${STEPS:-400}
export PATH="$HOME/.cargo/bin:$PATH" OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
say() { echo "plugin-check: $*"; }
die() { echo "plugin-check: ERROR: $*" >&2; exit 1; }

# --- 1. LAMMPS from Debian's source package ------------------------------------------------
source "$ROOT/scripts/lammps-source.sh"
fetch_source() { lammps_source "$CACHE/src"; }

build_lammps() {
  local src=$1 build=$CACHE/build prefix=$CACHE/install
  if [ -x "$prefix/bin/lmp" ] && [ -f "$CACHE/stamp" ]; then return; fi
  command -v mpicxx >/dev/null || die "MPI compiler wrapper missing: apt-get install libopenmpi-dev"
  say "configuring LAMMPS ($src) in $build"
  cmake -S "$src/cmake" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$prefix" \
    -DCMAKE_INSTALL_LIBDIR=lib -DCMAKE_INSTALL_RPATH="$prefix/lib" -DBUILD_SHARED_LIBS=on \
    -DBUILD_MPI=on -DBUILD_OMP=off -DLAMMPS_EXCEPTIONS=on -DPKG_PLUGIN=on -DPKG_GRANULAR=on \
    -DWITH_JPEG=off -DWITH_PNG=off -DWITH_GZIP=off -DWITH_FFMPEG=off -DBUILD_TOOLS=off \
    -DBUILD_DOC=off -DBUILD_LAMMPS_SHELL=off -DENABLE_TESTING=off >"$CACHE/configure.log" 2>&1 \
    || { tail -n 30 "$CACHE/configure.log"; die "LAMMPS configure failed (log: $CACHE/configure.log)"; }
  say "building LAMMPS (nice -n 19, -j$JOBS; log: $CACHE/build.log)"
  nice -n 19 cmake --build "$build" -j"$JOBS" >"$CACHE/build.log" 2>&1 \
    || { tail -n 30 "$CACHE/build.log"; die "LAMMPS build failed (log: $CACHE/build.log)"; }
  cmake --install "$build" >"$CACHE/install.log" 2>&1 || die "LAMMPS install failed"
  echo "$src" >"$CACHE/stamp"
}

SRC=$(fetch_source)
build_lammps "$SRC"
LMP=$CACHE/install/bin/lmp
help=$("$LMP" -h) || die "$LMP -h failed"
grep -A3 '^Installed packages' <<<"$help" | grep -qw PLUGIN || die "$LMP has no PLUGIN package"
libs=$(ldd "$LMP")
grep -q "liblammps.*=> $CACHE/install/lib/" <<<"$libs" \
  || die "$LMP does not load its own liblammps (no RPATH?): $(grep liblammps <<<"$libs")"
say "PLUGIN LAMMPS: $LMP (LAMMPS $(sed -n 's/.*LAMMPS_VERSION "\(.*\)"/\1/p' "$SRC/src/version.h"))"
[ "${1:-}" = "--lammps" ] && exit 0

# --- 2. the plugin, built as a user would -----------------------------------------------------
PLUGIN_BUILD=${PLUGIN_BUILD:-$ROOT/build/plugin-check}
mkdir -p "$(dirname "$PLUGIN_BUILD")"
say "building the plugin in $PLUGIN_BUILD"
cmake -S cmake -B "$PLUGIN_BUILD" -DLAMMPS_DIR="$CACHE/install/lib/cmake/LAMMPS" \
  -DLAMMPS_SOURCE_DIR="$SRC" -DLBSPINNER_CARGO_TARGET_DIR="$ROOT/target/plugin-cargo" \
  >"$PLUGIN_BUILD.configure.log" 2>&1 || { cat "$PLUGIN_BUILD.configure.log"; die "plugin configure failed"; }
grep "lbspinner plugin:" "$PLUGIN_BUILD.configure.log"
nice -n 5 cmake --build "$PLUGIN_BUILD" >"$PLUGIN_BUILD.build.log" 2>&1 \
  || { tail -n 30 "$PLUGIN_BUILD.build.log"; die "plugin build failed"; }
PLUGIN=$PLUGIN_BUILD/lbspinnerplugin.so

# --- 3. the same run through `plugin load` and through lmp_spinner ---------------------------
SPINNER=${LMP_SPINNER:-}
if [ -z "$SPINNER" ]; then
  nice -n 5 cargo build --release --bin lmp_spinner -q
  SPINNER=$ROOT/target/release/lmp_spinner
fi
work=$(mktemp -d "${TMPDIR:-/tmp}/plugin-check.XXXXXX")
# full-precision values after the input's own thermo output (which prints 10 digits)
tail_cmds='variable bits_omega format omega %.17g
variable bits_alpha format alpha %.17g
variable torque_z equal f_hydro[6]
variable bits_torque format torque_z %.17g
print "BITS omega ${bits_omega} alpha ${bits_alpha} torque_z ${bits_torque}"'
printf 'include %s\n%s\n' "$ROOT/lammps-inputs/single_spinner.in" "$tail_cmds" >"$work/builtin.in"
printf 'plugin load %s\ninclude %s\n%s\n' "$PLUGIN" "$ROOT/lammps-inputs/single_spinner.in" "$tail_cmds" >"$work/plugin.in"
# the numbers of a log: thermo rows and the BITS line
numbers() { awk '/^ *Step /{t=1; next} /^Loop time/{t=0} t && /^ *[0-9]/{print} /^BITS /{print}' "$1"; }
run() { # exe input np name
  mkdir -p "$work/$4"
  RAYON_NUM_THREADS=1 mpirun -np "$3" --oversubscribe "$1" -in "$work/$2" -screen none \
    -log "$work/$4/log.lammps" -var steps "$STEPS" -var outdir "$work/$4" >"$work/$4/stdout" 2>&1 \
    || { cat "$work/$4/stdout"; tail -n 20 "$work/$4/log.lammps"; die "run $4 failed"; }
}
status=0
for np in 1 2; do
  run "$SPINNER" builtin.in "$np" "lmp_spinner_np$np"
  run "$LMP" plugin.in "$np" "plugin_np$np"
  grep -q "Loading plugin: lattice-Boltzmann" "$work/plugin_np$np/log.lammps" \
    || die "the plugin run did not load the plugin (log: $work/plugin_np$np/log.lammps)"
  a=$(numbers "$work/lmp_spinner_np$np/log.lammps"); b=$(numbers "$work/plugin_np$np/log.lammps")
  [ -n "$a" ] && grep -q '^BITS' <<<"$a" || die "no thermo/BITS output from lmp_spinner ($work)"
  if [ "$a" = "$b" ]; then
    say "$np rank(s): plugin load and lmp_spinner identical over $(wc -l <<<"$a") lines; $(grep '^BITS' <<<"$a")"
  else
    say "$np rank(s): DIFFERENT"; diff <(echo "$a") <(echo "$b") || true; status=1
  fi
done
[ $status = 0 ] && rm -rf "$work" && say "PASS: plugin on a real PLUGIN LAMMPS equals lmp_spinner bitwise on 1 and 2 ranks"
exit $status
