// For python/lbspinner: which LAMMPS this library was compiled against, so that registering the
// fix with a different LAMMPS (another ABI) is refused instead of crashing. The registration
// itself is lbspinner_register_fix of cpp/driver.cpp, the same as lmp_spinner's.

extern "C" int lbspinner_lammps_version()
{
  return LBSPINNER_LAMMPS_VERSION;
}
