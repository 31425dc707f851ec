# Sourced by plugin-check.sh and peer-check.sh: Debian's LAMMPS 29 Sep 2021 source package.
#   lammps_source DIR...   prints the path of an unpacked lammps-*/ source tree: the first DIR
#                          that holds one, else `apt-get source lammps` into the first DIR.
# apt runs with a private configuration whose deb-src entries are the machine's own Debian
# entries (deb822 `Types: deb` files and one-line `deb` lists) turned into source entries, so it
# works behind whatever mirror the machine uses; the system's sources are left untouched.
# Needs `say` and `die` from the caller.
lammps_source() {
  local dir src cache=$1
  for dir in "$@"; do
    src=$(ls -d "$dir"/lammps-*/ 2>/dev/null | head -n1 || true)
    if [ -n "$src" ] && [ -f "$src/src/version.h" ]; then echo "${src%/}"; return; fi
  done
  command -v dpkg-source >/dev/null || die "dpkg-source missing: apt-get install dpkg-dev"
  local apt_dir=$cache/apt f n=0
  mkdir -p "$apt_dir/lists/partial" "$apt_dir/cache/archives/partial" "$apt_dir/parts" "$cache"
  rm -f "$apt_dir/parts/"*
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] && grep -qi 'debian' "$f" || continue
    sed 's/^Types:.*/Types: deb-src/' "$f" >"$apt_dir/parts/$(basename "$f")"
    n=$((n + 1))
  done
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [ -f "$f" ] && grep -q '^deb .*debian' "$f" || continue
    grep '^deb .*debian' "$f" | sed 's/^deb /deb-src /' >"$apt_dir/parts/$(basename "$f")"
    n=$((n + 1))
  done
  ((n > 0)) || die "no Debian entries in /etc/apt/sources.list{,.d}: cannot find a deb-src mirror for LAMMPS"
  local apt=(apt-get -q -o Dir::Etc::SourceList=/dev/null -o "Dir::Etc::SourceParts=$apt_dir/parts"
             -o "Dir::State::Lists=$apt_dir/lists" -o "Dir::Cache=$apt_dir/cache" -o "APT::Sandbox::User=$(id -un)")
  say "fetching Debian's LAMMPS source (apt-get source lammps) into $cache" >&2
  "${apt[@]}" update >&2 || die "apt-get update of the deb-src index failed"
  (cd "$cache" && "${apt[@]}" source lammps >&2) || die "apt-get source lammps failed"
  src=$(ls -d "$cache"/lammps-*/ | head -n1)
  echo "${src%/}"
}
