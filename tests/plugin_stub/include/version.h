// Test stand-in: Debian's liblammps-dev ships no version.h.
#define LAMMPS_VERSION "29 Sep 2021"
