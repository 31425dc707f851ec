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
  void post_run() override;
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

  double active_torque[3];        // constant components of the torque keyword
  std::string torque_var[3];      // components given as v_name: the variable's name
  int torque_var_index[3];        // and its index (-1: constant)
  double **torque_atom;           // atom-style torque components of this step
  int maxtorque = 0;
  double **loads;                 // per atom (array_atom): hydrodynamic force, torque (held),
                                  // lubrication force, torque (this step), LAMMPS units
  int reverse_column;             // first column the reverse communication sums into (or
                                  // BUFFERS: the Rust buffers of all-atom entries)
  double shim_seconds = 0.0;      // this run's time applying held loads and torques
  bigint run_first_step = 0;
  bigint totals_step;       // timestep of the cached thermo totals
  double totals[10];        // force, torque, max speed, Mach, mass, kinetic energy

  void couple();
  void hold_partial();
  void lubricate();
  void pack_spheres();
  void scatter_loads(int);
  void evaluate_torques();
  void active_torque_of(int, double *) const;
  lbspinner::SphereSummary summarize_spheres();
  lbspinner::BoxInfo box_info();
  void update_totals();
  void apply_loads();
  void all_ranks_error(const std::string &);
};

}    // namespace LAMMPS_NS

#endif
#endif
