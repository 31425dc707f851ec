// Plugin entry point: registers fix lb/spinner with a LAMMPS that has the PLUGIN package.
// Built by cmake/CMakeLists.txt only; lmp_spinner registers the fix itself (cpp/driver.cpp).

#include "lammpsplugin.h"

#include "fix_lb_spinner.h"
#include "version.h"

using namespace LAMMPS_NS;

static Fix *create_fix_lb_spinner(LAMMPS *lmp, int narg, char **arg)
{
  return new FixLbSpinner(lmp, narg, arg);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  lammpsplugin_t plugin;
  auto register_plugin = (lammpsplugin_regfunc) regfunc;
  plugin.version = LAMMPS_VERSION;
  plugin.style = "fix";
  plugin.name = "lb/spinner";
  plugin.info = "lattice-Boltzmann fluid with partially saturated cells (lbspinner)";
  plugin.author = "lbspinner developers";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &create_fix_lb_spinner;
  plugin.handle = handle;
  (*register_plugin)(&plugin, (LAMMPS *) lmp);
}
