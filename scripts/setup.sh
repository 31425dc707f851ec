#!/usr/bin/env bash
# Installs what a fresh Debian machine lacks to build and run lbspinner. Idempotent: when
# everything is present it only checks (a second or two).
set -euo pipefail

PACKAGES=(lammps liblammps-dev libfmt-dev openmpi-bin libopenmpi-dev cmake clang libclang-dev
          pkg-config python3 python3-numpy python3-matplotlib fonts-dejavu-core liggghts
          python3-lammps python3-mpi4py)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing Debian packages: ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" != 0 ]; then SUDO="sudo"; fi
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

if ! command -v cargo >/dev/null 2>&1; then
  if [ -x "$HOME/.cargo/bin/cargo" ]; then
    export PATH="$HOME/.cargo/bin:$PATH"
  else
    echo "setup: no Rust toolchain (cargo) found; install one with rustup (https://rustup.rs)" >&2
    exit 1
  fi
fi
echo "setup: Debian packages and Rust toolchain present"
