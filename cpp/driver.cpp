// Registration of fix lb/spinner in a LAMMPS instance made by the Rust driver, and the input
// loop of LAMMPS's own main(). Debian's LAMMPS has no PLUGIN package, but Modify::fix_map is
// public: inserting a creator there makes "fix ID group lb/spinner ..." a normal fix style.

#include "fix_lb_spinner.h"

#include "input.h"
#include "lammps.h"
#include "modify.h"

#include <exception>
#include <mpi.h>
#include <typeinfo>
#include <cstdio>
#include <cstring>

using namespace LAMMPS_NS;

namespace {
Fix *create_fix_lb_spinner(LAMMPS *lmp, int narg, char **arg)
{
  return new FixLbSpinner(lmp, narg, arg);
}
}    // namespace

extern "C" void lbspinner_register_fix(void *handle)
{
  auto lmp = static_cast<LAMMPS *>(handle);
  (*lmp->modify->fix_map)["lb/spinner"] = &create_fix_lb_spinner;
}

// Returns the process exit code. LAMMPS (built with exceptions) has printed an error message
// before it throws; an abort-type error (error->one on some ranks) must abort all ranks.
extern "C" int lbspinner_run_input(void *handle)
{
  auto lmp = static_cast<LAMMPS *>(handle);
  try {
    lmp->input->file();
  } catch (std::exception &e) {
    const char *type = typeid(e).name();
    fflush(stdout);
    if (std::strstr(type, "AbortException")) MPI_Abort(MPI_COMM_WORLD, 1);
    MPI_Barrier(MPI_COMM_WORLD);
    return 1;
  }
  return 0;
}
