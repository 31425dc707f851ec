/* ----------------------------------------------------------------------
   fix lb/spinner: glue between LAMMPS and the Rust solver of lbspinner.

   Syntax:
     fix ID group-ID lb/spinner dx D density RHO viscosity ETA keyword values ...
   keywords, their units, ranges and defaults: src/params.rs and README.md.

   All physics, and the parsing and validation of every keyword, is in Rust
   (src/params.rs); this file hands the argument words and the owned and ghost
   sphere data to Rust, sums ghost loads onto their owners (reverse
   communication), applies the stored loads every step and turns Rust errors
   into LAMMPS errors.
------------------------------------------------------------------------- */

#include "fix_lb_spinner.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "memory.h"
#include "input.h"
#include "modify.h"
#include "update.h"
#include "utils.h"
#include "variable.h"

#include "lbspinner/src/bridge.rs.h"
#include "rust/cxx.h"

#include <array>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr int NLOAD = 6;         // force xyz, torque xyz
constexpr int HYDRO = 0;         // columns of `loads`: the held hydrodynamic force and torque,
constexpr int LUB = NLOAD;       // then the lubrication force and torque of this step
constexpr int NCOL = 2 * NLOAD;
constexpr int BUFFERS = -1;      // reverse communication of Rust's load buffers, entry i = atom i
}

struct FixLbSpinner::Impl {
  explicit Impl(rust::Box<lbspinner::FixSolver> s) : solver(std::move(s)), interface(solver->interface()) {}
  rust::Box<lbspinner::FixSolver> solver;
  lbspinner::FixInterface interface;
  // packed sphere data of one coupling call: owned group members, then ghosts
  std::vector<int> index;
  size_t n_owned = 0;
  std::vector<double> x, v, omega, radius, force, torque;
  std::vector<int64_t> tag;
  // the entries are all owned and ghost atoms in LAMMPS's order (group all): entry j is atom j
  bool all_atoms = false;

  // the packed data as the bridge's view (valid until the buffers are resized)
  lbspinner::SphereData view()
  {
    return lbspinner::SphereData{n_owned,
                                 rust::Slice<const double>(x.data(), x.size()),
                                 rust::Slice<const double>(v.data(), v.size()),
                                 rust::Slice<const double>(omega.data(), omega.size()),
                                 rust::Slice<const double>(radius.data(), radius.size()),
                                 rust::Slice<const int64_t>(tag.data(), tag.size()),
                                 rust::Slice<double>(force.data(), force.size()),
                                 rust::Slice<double>(torque.data(), torque.size())};
  }
};

/* ---------------------------------------------------------------------- */

FixLbSpinner::FixLbSpinner(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), torque_atom(nullptr), loads(nullptr), reverse_column(HYDRO), totals_step(-1)
{
  if (!atom->sphere_flag)
    error->all(FLERR, std::string("fix lb/spinner requires atom style sphere"));

  // the keywords are Rust's to parse (src/params.rs): hand over the words after the style
  rust::Vec<rust::String> words;
  for (int i = 3; i < narg; i++) words.push_back(rust::String(arg[i]));
  try {
    impl = std::make_unique<Impl>(lbspinner::new_solver(rust::Slice<const rust::String>(words.data(), words.size())));
  } catch (rust::Error &e) {
    error->all(FLERR, std::string(e.what()));
  }
  const lbspinner::FixInterface &interface = impl->interface;
  nevery = interface.nevery;
  for (int k = 0; k < 3; k++) {
    active_torque[k] = interface.active_torque[k];
    torque_var[k] = std::string(interface.torque_variables[k]);
    torque_var_index[k] = -1;
  }
  if (interface.peratom_columns != NCOL)
    error->all(FLERR, std::string("fix lb/spinner internal error: per-atom columns of shim and solver differ"));

  comm_reverse = NLOAD;
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 9;
  global_freq = 1;
  extscalar = 1;
  extvector = -1;    // per entry, from Rust: totals are extensive, the fastest speed is not
  extlist = new int[9];
  for (int k = 0; k < 9; k++) extlist[k] = interface.thermo_extensive[k];
  peratom_flag = 1;
  size_peratom_cols = NCOL;
  peratom_freq = 1;
  restart_global = 1;
  restart_peratom = 1;
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nmax; i++)
    for (int k = 0; k < NCOL; k++) loads[i][k] = 0.0;
}

FixLbSpinner::~FixLbSpinner()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(loads);
  memory->destroy(torque_atom);
  delete[] extlist;
}

int FixLbSpinner::setmask()
{
  return POST_FORCE;
}

/* the LB time step is nevery * dt: a timestep that changes during a run would change tau */

void FixLbSpinner::reset_dt()
{
  error->all(FLERR,
             std::string("fix lb/spinner cannot follow a timestep that changes during a run "
                         "(fix dt/reset): the LB time step nevery * dt sets tau"));
}

/* ---------------------------------------------------------------------- */

void FixLbSpinner::init()
{
  int count = 0;
  for (int i = 0; i < modify->nfix; i++)
    if (strcmp(modify->fix[i]->style, style) == 0) count++;
  if (count > 1)
    error->all(FLERR,
               std::string("Only one fix lb/spinner may be defined: each one is a fluid of its own and "
                           "would add its loads to the same spheres"));
  for (int k = 0; k < 3; k++) {
    if (torque_var[k].empty()) continue;
    torque_var_index[k] = input->variable->find(torque_var[k].c_str());
    if (torque_var_index[k] < 0)
      error->all(FLERR, "Variable " + torque_var[k] + " for fix lb/spinner torque does not exist");
    if (!input->variable->equalstyle(torque_var_index[k]) && !input->variable->atomstyle(torque_var_index[k]))
      error->all(FLERR, "Variable " + torque_var[k] + " for fix lb/spinner torque is not equal- or atom-style");
  }
  if (comm->style != 0)
    error->all(FLERR,
               std::string("fix lb/spinner requires comm_style brick: its lattice is split over a "
                           "grid of bricks (comm_style tiled, e.g. for balance rcb, is not supported)"));
  if (!comm->ghost_velocity)
    error->all(FLERR,
               std::string("fix lb/spinner requires ghost atoms with velocities: "
                           "add 'comm_modify vel yes' to the input"));
}

/* global extrema over the group's spheres, for the setup table and checks */

lbspinner::SphereSummary FixLbSpinner::summarize_spheres()
{
  int nlocal = atom->nlocal;
  int *mask = atom->mask;
  double local_min[2] = {INFINITY, INFINITY};    // diameter, mass
  double local_max[4] = {0.0, 0.0, 0.0, 0.0};    // diameter, speed, spin, active torque
  evaluate_torques();
  double count = 0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double d = 2.0 * atom->radius[i];
    double *v = atom->v[i], *w = atom->omega[i];
    local_min[0] = std::fmin(local_min[0], d);
    local_min[1] = std::fmin(local_min[1], atom->rmass[i]);
    local_max[0] = std::fmax(local_max[0], d);
    local_max[1] = std::fmax(local_max[1], std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
    local_max[2] = std::fmax(local_max[2], std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]));
    double t[3];
    active_torque_of(i, t);
    local_max[3] = std::fmax(local_max[3], std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]));
    count += 1.0;
  }
  double global_min[2], global_max[4], total;
  MPI_Allreduce(local_min, global_min, 2, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(local_max, global_max, 4, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(&count, &total, 1, MPI_DOUBLE, MPI_SUM, world);

  lbspinner::SphereSummary summary{};
  summary.count = (uint64_t) total;
  summary.d_min = global_min[0];
  summary.m_min = global_min[1];
  summary.d_max = global_max[0];
  summary.speed_max = global_max[1];
  summary.omega_max = global_max[2];
  summary.torque_max = global_max[3];
  return summary;
}

/* the box, this rank's part of it and its neighbours */

lbspinner::BoxInfo FixLbSpinner::box_info()
{
  lbspinner::BoxInfo box{};
  for (int k = 0; k < 3; k++) {
    box.lo[k] = domain->boxlo[k];
    box.hi[k] = domain->boxhi[k];
    box.periodic[k] = domain->periodicity[k] != 0;
    box.sublo[k] = domain->sublo[k];
    box.subhi[k] = domain->subhi[k];
    box.procgrid[k] = comm->procgrid[k];
    box.procneigh[2 * k] = comm->procneigh[k][0];
    box.procneigh[2 * k + 1] = comm->procneigh[k][1];
  }
  box.triclinic = domain->triclinic != 0;
  box.comm_fortran = (int64_t) MPI_Comm_c2f(world);
  box.nprocs = comm->nprocs;
  box.dt = update->dt;
  box.cutghost = std::fmin(comm->cutghost[0], std::fmin(comm->cutghost[1], comm->cutghost[2]));
  return box;
}

void FixLbSpinner::setup(int /*vflag*/)
{
  // atoms may have been deleted or created since the totals were cached at this same step
  totals_step = -1;
  shim_seconds = 0.0;
  run_first_step = update->ntimestep;
  lbspinner::SphereSummary summary = summarize_spheres();
  lbspinner::BoxInfo box = box_info();

  // a setup error may be local to some ranks (their sub-domain): agree on it before erroring
  std::string message;
  try {
    auto out = impl->solver->setup(box, summary);
    if (comm->me == 0) {
      utils::logmesg(lmp, std::string(out.table));
      for (auto &w : out.warnings) error->warning(FLERR, std::string(w));
    }
  } catch (rust::Error &e) {
    message = e.what();
  }
  all_ranks_error(message);

  bool coupled = impl->solver->coupling_due(update->ntimestep, true);
  if (coupled) couple();
  apply_loads();
  if (coupled && impl->interface.held_partial) hold_partial();
  if (impl->interface.lubrication) lubricate();
}

void FixLbSpinner::post_force(int /*vflag*/)
{
  bool coupled = impl->solver->coupling_due(update->ntimestep, false);
  if (coupled) couple();
  double start = MPI_Wtime();
  apply_loads();
  shim_seconds += MPI_Wtime() - start;
  if (coupled && impl->interface.held_partial) hold_partial();
  if (impl->interface.lubrication) lubricate();
}

/* the fix's own timing breakdown of the run (printed just before LAMMPS's own) */

void FixLbSpinner::post_run()
{
  try {
    auto table = impl->solver->run_report(shim_seconds, update->ntimestep - run_first_step);
    if (comm->me == 0) utils::logmesg(lmp, std::string(table));
  } catch (rust::Error &e) {
    error->one(FLERR, std::string(e.what()));
  }
}

/* ----------------------------------------------------------------------
   one coupling interval: pack owned then ghost group members, call Rust,
   scatter loads onto atoms and sum ghost contributions onto their owners
------------------------------------------------------------------------- */

void FixLbSpinner::pack_spheres()
{
  int nlocal = atom->nlocal;
  int nall = nlocal + atom->nghost;
  int *mask = atom->mask;
  Impl &m = *impl;

  m.all_atoms = false;
  m.index.clear();
  for (int i = 0; i < nall; i++)
    if (mask[i] & groupbit) m.index.push_back(i);
  size_t n = m.index.size();
  m.n_owned = 0;
  for (int i : m.index)
    if (i < nlocal) m.n_owned++;

  m.x.resize(3 * n);
  m.v.resize(3 * n);
  m.omega.resize(3 * n);
  m.radius.resize(n);
  m.tag.resize(n);
  m.force.resize(3 * n);
  m.torque.resize(3 * n);
  for (size_t j = 0; j < n; j++) {
    int i = m.index[j];
    for (int k = 0; k < 3; k++) {
      m.x[3 * j + k] = atom->x[i][k];
      m.v[3 * j + k] = atom->v[i][k];
      m.omega[3 * j + k] = atom->omega[i][k];
    }
    m.radius[j] = atom->radius[i];
    m.tag[j] = atom->tag[i];
  }
}

/* the Rust loads of the packed spheres into columns column..column+5 of `loads`, ghosts summed
   onto their owners */

void FixLbSpinner::scatter_loads(int column)
{
  Impl &m = *impl;
  int nall = atom->nlocal + atom->nghost;
  if (m.all_atoms) {
    // every atom is an entry: each row is written, none needs clearing
    for (int i = 0; i < nall; i++)
      for (int k = 0; k < 3; k++) {
        loads[i][column + k] = m.force[3 * i + k];
        loads[i][column + 3 + k] = m.torque[3 * i + k];
      }
  } else {
    for (int i = 0; i < nall; i++)
      for (int k = 0; k < NLOAD; k++) loads[i][column + k] = 0.0;
    for (size_t j = 0; j < m.index.size(); j++) {
      int i = m.index[j];
      for (int k = 0; k < 3; k++) {
        loads[i][column + k] = m.force[3 * j + k];
        loads[i][column + 3 + k] = m.torque[3 * j + k];
      }
    }
  }
  reverse_column = column;
  comm->reverse_comm_fix(this);
}

void FixLbSpinner::couple()
{
  pack_spheres();
  Impl &m = *impl;
  std::array<double, 3> lo, hi, sublo, subhi;
  for (int k = 0; k < 3; k++) {
    lo[k] = domain->boxlo[k];
    hi[k] = domain->boxhi[k];
    sublo[k] = domain->sublo[k];
    subhi[k] = domain->subhi[k];
  }
  try {
    auto out = m.solver->couple(update->ntimestep, lo, hi, sublo, subhi, m.view());
    // a fault every rank found at once (unstable fluid, NaN load, moving box): stop together
    if (!out.stop.empty()) error->all(FLERR, std::string(out.stop));
    for (auto &w : out.warnings) error->warning(FLERR, std::string(w));
  } catch (rust::Error &e) {
    error->one(FLERR, std::string(e.what()));
  }
  scatter_loads(HYDRO);
}

/* held_loads partial: the whole loads of this LB step are applied; until the next one the
   spheres hold only the part from their owner's sub-domain (Rust's held_part), which replaces
   the held columns (so per-atom output, thermo totals and restarts show what is held) */

void FixLbSpinner::hold_partial()
{
  Impl &m = *impl;
  std::string message;    // every rank stops together before the reverse communication
  try {
    m.solver->held_part(rust::Slice<double>(m.force.data(), m.force.size()),
                        rust::Slice<double>(m.torque.data(), m.torque.size()));
  } catch (rust::Error &e) {
    message = e.what();
  }
  all_ranks_error(message);
  scatter_loads(HYDRO);
}

/* lubrication corrections of this step, every step (they are stiff) */

void FixLbSpinner::lubricate()
{
  Impl &m = *impl;
  int nlocal = atom->nlocal;
  int nall = nlocal + atom->nghost;
  lbspinner::SphereData view;
  if (igroup == 0 && nall > 0) {
    // group all, every DEM step: hand Rust LAMMPS's own arrays (contiguous, 3 per atom), no copy
    m.all_atoms = true;
    m.n_owned = nlocal;
    m.tag.resize(nall);
    for (int i = 0; i < nall; i++) m.tag[i] = atom->tag[i];
    m.force.resize(3 * nall);
    m.torque.resize(3 * nall);
    view = lbspinner::SphereData{m.n_owned,
                                 rust::Slice<const double>(atom->x[0], 3 * (size_t) nall),
                                 rust::Slice<const double>(atom->v[0], 3 * (size_t) nall),
                                 rust::Slice<const double>(atom->omega[0], 3 * (size_t) nall),
                                 rust::Slice<const double>(atom->radius, (size_t) nall),
                                 rust::Slice<const int64_t>(m.tag.data(), m.tag.size()),
                                 rust::Slice<double>(m.force.data(), m.force.size()),
                                 rust::Slice<double>(m.torque.data(), m.torque.size())};
  } else {
    pack_spheres();
    view = m.view();
  }
  try {
    m.solver->lubricate(view);
  } catch (rust::Error &e) {
    error->one(FLERR, std::string(e.what()));
  }
  double **f = atom->f;
  double **torque = atom->torque;
  if (m.all_atoms) {
    // entry i is atom i: the ghosts' shares go onto their owners in Rust's buffers, then each
    // owned atom's load is kept (per-atom output) and added, in one pass
    reverse_column = BUFFERS;
    comm->reverse_comm_fix(this);
    for (int i = 0; i < atom->nlocal; i++)
      for (int k = 0; k < 3; k++) {
        loads[i][LUB + k] = m.force[3 * i + k];
        loads[i][LUB + 3 + k] = m.torque[3 * i + k];
        f[i][k] += loads[i][LUB + k];
        torque[i][k] += loads[i][LUB + 3 + k];
      }
    return;
  }
  scatter_loads(LUB);
  int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (int k = 0; k < 3; k++) {
      f[i][k] += loads[i][LUB + k];
      torque[i][k] += loads[i][LUB + 3 + k];
    }
  }
}

/* ----------------------------------------------------------------------
   collective error: if any rank has a message, every rank stops with the
   message of the lowest such rank
------------------------------------------------------------------------- */

void FixLbSpinner::all_ranks_error(const std::string &message)
{
  int mine = message.empty() ? comm->nprocs : comm->me;
  int first;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, world);
  if (first == comm->nprocs) return;
  int length = (comm->me == first) ? (int) message.size() : 0;
  MPI_Bcast(&length, 1, MPI_INT, first, world);
  std::string text(length, ' ');
  if (comm->me == first) text = message;
  MPI_Bcast(&text[0], length, MPI_CHAR, first, world);
  error->all(FLERR, text);
}

/* the active torques of this step: variables, where the torque keyword names them, evaluated
   as fix addforce does */

void FixLbSpinner::evaluate_torques()
{
  bool atom_style = false;
  for (int k = 0; k < 3; k++)
    if (torque_var_index[k] >= 0 && input->variable->atomstyle(torque_var_index[k])) atom_style = true;
  if (atom_style && atom->nmax > maxtorque) {
    maxtorque = atom->nmax;
    memory->destroy(torque_atom);
    memory->create(torque_atom, maxtorque, 3, "lb/spinner:torque_atom");
  }
  bool any = false;
  for (int k = 0; k < 3; k++) any = any || torque_var_index[k] >= 0;
  if (!any) return;
  modify->clearstep_compute();
  for (int k = 0; k < 3; k++) {
    int ivar = torque_var_index[k];
    if (ivar < 0) continue;
    if (input->variable->equalstyle(ivar))
      active_torque[k] = input->variable->compute_equal(ivar);
    else
      input->variable->compute_atom(ivar, igroup, &torque_atom[0][k], 3, 0);
  }
  modify->addstep_compute(update->ntimestep + 1);
}

void FixLbSpinner::active_torque_of(int i, double *t) const
{
  for (int k = 0; k < 3; k++) {
    int ivar = torque_var_index[k];
    bool per_atom = ivar >= 0 && torque_atom && input->variable->atomstyle(ivar);
    t[k] = per_atom ? torque_atom[i][k] : active_torque[k];
  }
}

/* the held hydrodynamic loads plus the active torque, on owned group members */

void FixLbSpinner::apply_loads()
{
  evaluate_torques();
  double **f = atom->f;
  double **torque = atom->torque;
  int *mask = atom->mask;
  int nlocal = atom->nlocal;
  bool per_atom = false;
  for (int k = 0; k < 3; k++)
    per_atom = per_atom || (torque_var_index[k] >= 0 && torque_atom && input->variable->atomstyle(torque_var_index[k]));
  double t[3] = {active_torque[0], active_torque[1], active_torque[2]};
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (per_atom) active_torque_of(i, t);
    const double *held = loads[i] + HYDRO;
    for (int k = 0; k < 3; k++) {
      f[i][k] += held[k];
      torque[i][k] += held[3 + k] + t[k];
    }
  }
}

/* ----------------------------------------------------------------------
   thermo output: scalar = fluid kinetic energy; vector = total hydrodynamic
   force (1-3) and torque (4-6) on the group, fastest fluid speed (7),
   lattice Mach number of that speed (8), fluid mass (9)
------------------------------------------------------------------------- */

void FixLbSpinner::update_totals()
{
  if (totals_step == update->ntimestep) return;
  double local[NLOAD] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit)
      for (int k = 0; k < NLOAD; k++) local[k] += loads[i][HYDRO + k];
  MPI_Allreduce(local, totals, NLOAD, MPI_DOUBLE, MPI_SUM, world);
  try {
    auto fluid = impl->solver->fluid_totals();
    totals[6] = fluid.max_speed;
    totals[7] = fluid.mach;
    totals[8] = fluid.mass;
    totals[9] = fluid.kinetic_energy;
  } catch (rust::Error &e) {
    error->one(FLERR, std::string(e.what()));
  }
  totals_step = update->ntimestep;
}

double FixLbSpinner::compute_scalar()
{
  update_totals();
  return totals[9];
}

double FixLbSpinner::compute_vector(int n)
{
  update_totals();
  return totals[n];
}

/* ---------------------------------------------------------------------- */

int FixLbSpinner::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  if (reverse_column == BUFFERS) {
    const double *force = impl->force.data(), *torque = impl->torque.data();
    for (int i = first; i < first + n; i++) {
      for (int k = 0; k < 3; k++) buf[m++] = force[3 * i + k];
      for (int k = 0; k < 3; k++) buf[m++] = torque[3 * i + k];
    }
    return m;
  }
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < NLOAD; k++) buf[m++] = loads[i][reverse_column + k];
  return m;
}

void FixLbSpinner::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  if (reverse_column == BUFFERS) {
    double *force = impl->force.data(), *torque = impl->torque.data();
    for (int i = 0; i < n; i++) {
      for (int k = 0; k < 3; k++) force[3 * list[i] + k] += buf[m++];
      for (int k = 0; k < 3; k++) torque[3 * list[i] + k] += buf[m++];
    }
    return;
  }
  for (int i = 0; i < n; i++)
    for (int k = 0; k < NLOAD; k++) loads[list[i]][reverse_column + k] += buf[m++];
}

/* ---------------------------------------------------------------------- */

void FixLbSpinner::grow_arrays(int nmax)
{
  memory->grow(loads, nmax, NCOL, "lb/spinner:loads");
  array_atom = loads;
}

void FixLbSpinner::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int k = 0; k < NCOL; k++) loads[j][k] = loads[i][k];
}

int FixLbSpinner::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < NCOL; k++) buf[k] = loads[i][k];
  return NCOL;
}

int FixLbSpinner::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < NCOL; k++) loads[nlocal][k] = buf[k];
  return NCOL;
}

/* ----------------------------------------------------------------------
   restart: the fluid (global, written by rank 0 after a collective gather)
   and the step of the last coupling; per atom, the held loads. A restarted
   run continues exactly where the written one was.
------------------------------------------------------------------------- */

void FixLbSpinner::write_restart(FILE *fp)
{
  Impl &m = *impl;
  try {
    auto header = m.solver->restart_header();
    if (comm->me == 0) {
      int size = header.bytes;
      fwrite(&size, sizeof(int), 1, fp);
      fwrite(header.values.data(), sizeof(double), header.values.size(), fp);
    }
    size_t chunks = m.solver->restart_chunks();
    for (size_t c = 0; c < chunks; c++) {
      auto part = m.solver->restart_chunk(c);    // collective; only rank 0's holds values
      if (comm->me == 0) fwrite(part.data(), sizeof(double), part.size(), fp);
    }
  } catch (rust::Error &e) {
    error->one(FLERR, std::string(e.what()));
  }
}

void FixLbSpinner::restart(char *buf)
{
  auto record = reinterpret_cast<const double *>(buf);
  lbspinner::BoxInfo box = box_info();
  std::string message;
  try {
    // the header is checked against this fix and the box before its length is trusted
    size_t head = lbspinner::restart_header_length();
    size_t n = impl->solver->restart_length(box, rust::Slice<const double>(record, head));
    impl->solver->read_restart(box, rust::Slice<const double>(record, n));
  } catch (rust::Error &e) {
    message = e.what();
  }
  all_ranks_error(message);
}

int FixLbSpinner::pack_restart(int i, double *buf)
{
  buf[0] = NLOAD + 1;
  for (int k = 0; k < NLOAD; k++) buf[k + 1] = loads[i][HYDRO + k];
  return NLOAD + 1;
}

void FixLbSpinner::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  for (int k = 0; k < NLOAD; k++) loads[nlocal][HYDRO + k] = extra[nlocal][m++];
  for (int k = 0; k < NLOAD; k++) loads[nlocal][LUB + k] = 0.0;    // recomputed at setup
}

int FixLbSpinner::maxsize_restart()
{
  return NLOAD + 1;
}

int FixLbSpinner::size_restart(int /*nlocal*/)
{
  return NLOAD + 1;
}

double FixLbSpinner::memory_usage()
{
  double torques = torque_atom ? 3.0 * maxtorque * sizeof(double) : 0.0;
  return (double) atom->nmax * NCOL * sizeof(double) + torques + impl->solver->memory_bytes();
}
