# Sourced by run.sh and test.sh: from the repository root, install what is missing, put cargo on
# PATH, let OpenMPI run as root (CI and these machines run as root), build the executables.
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
export PATH="$HOME/.cargo/bin:$PATH"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cargo build --release --bins
