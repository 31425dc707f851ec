/* -*- c++ -*- ----------------------------------------------------------
   fix lb/spinner: lattice-Boltzmann fluid with partially saturated cells,
   computed by the Rust solver of lbspinner. This class is glue only.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(lb/spinner,FixLbSpinner);
// clang-format on
#else

#ifndef LMP_FIX_LB_SPINNER_H
#define LMP_FIX_LB_SPINNER_H

#include "fix.h"

namespace lbspinner {
struct BoxInfo;
struct SphereSummary;
}    // namespace lbspinner

#include <memory>
#include <string>

namespace LAMMPS_NS {

class FixLbSpinner : public Fix {
 public:
  FixLbSpinner(class LAMMPS *, int, char **);
  ~FixLbSpinner() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  void reset_dt() override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int maxsize_restart() override;
  int size_restart(int) override;
  double compute_scalar() override;
  double compute_vector(int) override;

 private:
  struct Impl;    // the Rust solver and its buffers, hidden from LAMMPS headers
  std::unique_ptr<Impl> impl;

  double active_torque[3];
  double **hydro;           // per-atom hydrodynamic force (0-2) and torque (3-5), LAMMPS units
  double **lub;             // per-atom lubrication force and torque of the current step
  double **reverse_target;  // the array the reverse communication sums into
  bigint totals_step;       // timestep of the cached thermo totals
  double totals[10];        // force, torque, max speed, Mach, mass, kinetic energy

  void couple();
  void lubricate();
  void pack_spheres();
  void scatter_loads(double **);
  lbspinner::SphereSummary summarize_spheres();
  lbspinner::BoxInfo box_info();
  void update_totals();
  void apply_loads();
  void all_ranks_error(const std::string &);
};

}    // namespace LAMMPS_NS

#endif
#endif
