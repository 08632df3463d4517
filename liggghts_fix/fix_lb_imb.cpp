#include "fix_lb_imb.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>

#include <unistd.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_gravity.h"
#include "force.h"
#include "group.h"
#include "lbm/coupled_fluid.hpp"
#include "lbm/io/vtk_writer.hpp"
#include "lbm/mpi/decomposition.hpp"
#include "lbm/solver.hpp"
#include "lbm/units.hpp"
#include "memory.h"
#include "modify.h"
#include "output.h"
#include "region.h"
#include "style_args.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {

constexpr int kHydroValues = 6;  // force x y z, torque x y z
constexpr double kMaxMach = 0.3;
constexpr double kPi = 3.14159265358979323846;
// The explicit IMB coupling diverges for grains lighter than the fluid (the added-mass
// instability): in bench/stability a colliding disc pair failed at rho_p/rho_f 0.85-0.95,
// depending on tau, and was stable from 1 (BENCHMARKS.md, "Stability envelope").
constexpr double kMinDensityRatio = 1.0;
// Source pressures above this fraction of rho c_s^2 leave the weakly compressible regime: the
// pressure-driven flow is off by about that fraction (bench/stability, injection sweep).
constexpr double kMaxSourceDensityDeviation = 0.1;
constexpr double kMaxTau = 1000.0;           // beyond it BGK/TRT no longer relax meaningfully
constexpr long kMaxCellsPerAxis = 1L << 30;  // lattice indices are int per axis
const char* const kFaceNames[6] = {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"};

// Global vector layout (doc/fix_lb_imb.txt): fixed entries, then two per source.
enum VectorIndex {
  kFluidMass = 0,
  kMaxVelocity,
  kMaxMachNumber,
  kForceX,
  kForceY,
  kForceZ,
  kLbSteps,
  kVelocityX,  // superficial (lattice-averaged) fluid velocity: momentum / (rho V_lattice)
  kVelocityY,
  kVelocityZ,
  kOutflowVolume,
  kFixedEntries
};

// Whole number of cells in `length`, or -1 when `length` is not a multiple of dx.
long whole_cells(double length, double dx) {
  const double n = length / dx;
  const long rounded = std::lround(n);
  return std::fabs(n - double(rounded)) <= 1e-6 * std::max(1.0, n) ? rounded : -1;
}

}  // namespace

FixLbImb::FixLbImb(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  parse(narg, arg);
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR,
               "Fix lb/imb requires atom_style granular (per-atom radius, rmass, omega, torque)");

  vector_flag = 1;
  size_vector = kFixedEntries + 2 * int(s_.sources.size());
  global_freq = 1;
  extvector = 0;
  peratom_flag = 1;
  size_peratom_cols = kHydroValues;
  peratom_freq = 1;
  restart_global = 1;
  restart_peratom = 1;
  comm_reverse = kHydroValues;
  create_attribute = 1;
  just_created = 0;  // else LIGGGHTS 3.8's Modify::setup calls set_arrays on every atom

  grow_arrays(atom->nmax);
  atom->add_callback(0);
  atom->add_callback(1);
  for (int i = 0; i < atom->nmax; ++i) std::fill(hydro_[i], hydro_[i] + kHydroValues, 0.0);
}

FixLbImb::~FixLbImb() {
  atom->delete_callback(id, 0);
  atom->delete_callback(id, 1);
  memory->destroy(hydro_);
  if (lattice_comm_ != MPI_COMM_NULL) MPI_Comm_free(&lattice_comm_);
}

int FixLbImb::setmask() {
  return POST_FORCE | POST_RUN;
}

// ---------------------------------------------------------------------------------------------
// Input

void FixLbImb::parse(int narg, char** arg) {
  bplbm::StyleArgs args(lmp, "fix lb/imb", narg, arg, 3);
  bool have_dx = false, have_nu = false, have_rho = false;
  while (!args.done()) {
    const char* key = args.word("keyword");
    if (!std::strcmp(key, "dx")) {
      s_.dx = args.greater("dx", 0);
      have_dx = true;
    } else if (!std::strcmp(key, "nu")) {
      s_.nu = args.greater("nu", 0);
      have_nu = true;
    } else if (!std::strcmp(key, "rho")) {
      s_.rho = args.greater("rho", 0);
      have_rho = true;
    } else if (!std::strcmp(key, "tau")) {
      s_.tau = args.greater("tau", 0.5);
    } else if (!std::strcmp(key, "dt_lb")) {
      s_.dt_lb = args.greater("dt_lb", 0);
    } else if (!std::strcmp(key, "collision")) {
      s_.collision = args.choice<lbm::CollisionModel>(
          "collision", {{"bgk", lbm::CollisionModel::bgk}, {"trt", lbm::CollisionModel::trt}});
      if (args.accept("magic")) s_.magic = args.greater("magic", 0);
    } else if (!std::strcmp(key, "les")) {
      s_.les_cs = args.in_range("les Cs", 0, 1);
    } else if (!std::strcmp(key, "weighting")) {
      s_.weighting = args.choice<lbm::imb::Weighting>(
          "weighting",
          {{"b1", lbm::imb::Weighting::fraction}, {"b2", lbm::imb::Weighting::noble_torczynski}});
    } else if (!std::strcmp(key, "substeps")) {
      s_.substeps = args.accept("auto") ? 0 : args.integer_at_least("substeps", 1);
    } else if (!std::strcmp(key, "bc")) {
      using B = lbm::BoundaryType;
      const int face = args.choice<int>(
          "bc face", {{"xlo", 0}, {"xhi", 1}, {"ylo", 2}, {"yhi", 3}, {"zlo", 4}, {"zhi", 5}});
      Face& f = s_.faces[face];
      f.given = true;
      f.type = args.choice<B>("bc type", {{"periodic", B::periodic},
                                          {"wall", B::wall},
                                          {"velocity", B::velocity},
                                          {"pressure", B::pressure},
                                          {"outflow", B::outflow}});
      if (f.type == B::velocity)
        for (double& v : f.value) v = args.number("bc velocity component");
      if (f.type == B::pressure) f.value[0] = args.number("bc pressure");
    } else if (!std::strcmp(key, "force")) {
      for (double& g : s_.body_acceleration) g = args.number("force component");
    } else if (!std::strcmp(key, "buoyancy")) {
      s_.buoyancy = args.yes_no("buoyancy");
    } else if (!std::strcmp(key, "source")) {
      Source src;
      src.region = args.word("source region-ID");
      if (domain->find_region(src.region.c_str()) < 0)
        args.fail("source region %s does not exist", src.region.c_str());
      src.pressure = args.choice<bool>("source kind", {{"pressure", true}, {"rate", false}});
      src.value = src.pressure ? args.number("source pressure") : args.number("source rate");
      if (src.pressure && args.accept("ramp")) src.ramp = args.at_least("source ramp", 0);
      s_.sources.push_back(src);
    } else if (!std::strcmp(key, "radius_scale")) {
      s_.radius_scale = args.in_range("radius_scale", 0.1, 1.0);
    } else if (!std::strcmp(key, "remap_tolerance")) {
      s_.remap_tolerance = args.at_least("remap_tolerance", 0);
    } else if (!std::strcmp(key, "init")) {
      if (args.choice<bool>("init", {{"velocity", true}, {"pressure", false}})) {
        for (double& v : s_.init_velocity) v = args.number("init velocity component");
      } else {
        s_.init_pressure = args.number("init pressure");
      }
    } else if (!std::strcmp(key, "vtk")) {
      s_.vtk_every = args.integer_at_least("vtk N", 1);
      s_.vtk_dir = args.word("vtk directory");
    } else if (!std::strcmp(key, "checkpoint")) {
      s_.checkpoint_every = args.integer_at_least("checkpoint N", 1);
      s_.checkpoint_file = args.word("checkpoint file");
    } else if (!std::strcmp(key, "restart")) {
      s_.restart_file = args.word("restart file");
    } else if (!std::strcmp(key, "thickness")) {
      s_.thickness = args.greater("thickness", 0);
    } else if (!std::strcmp(key, "guard")) {
      s_.guard_every = args.integer_at_least("guard N", 1);
    } else if (!std::strcmp(key, "extent")) {
      for (double& bound : s_.extent) bound = args.number("extent bound");
      s_.have_extent = true;
    } else {
      args.fail(
          "unknown keyword '%s' (allowed: dx, nu, rho, tau, dt_lb, collision, les, "
          "weighting, substeps, bc, force, buoyancy, source, radius_scale, remap_tolerance, init, "
          "vtk, checkpoint, restart, thickness, guard, extent)",
          key);
    }
  }
  if (!have_dx || !have_nu || !have_rho)
    args.fail("dx, nu and rho are required (missing:%s%s%s)", have_dx ? "" : " dx",
              have_nu ? "" : " nu", have_rho ? "" : " rho");
  if ((s_.tau > 0) == (s_.dt_lb > 0)) args.fail("give exactly one of tau and dt_lb");
  if (domain->dimension == 2 && (s_.faces[4].given || s_.faces[5].given))
    args.fail("in 2D the z faces are periodic (bc zlo/zhi must not be set)");
  for (int a = 0; s_.have_extent && a < domain->dimension; ++a)
    if (!(s_.extent[2 * a] < s_.extent[2 * a + 1]))
      args.fail("extent %c = [%g, %g] is empty: the upper bound must exceed the lower", "xyz"[a],
                s_.extent[2 * a], s_.extent[2 * a + 1]);
}

// ---------------------------------------------------------------------------------------------
// Setup

void FixLbImb::init() {
  if (atom->map_style == 0)
    error->all(FLERR, "Fix lb/imb needs an atom map: add 'atom_modify map array'");
  if (!comm->ghost_velocity)
    error->all(FLERR, "Fix lb/imb needs ghost atom velocities: add 'communicate single vel yes'");
  if (domain->triclinic) error->all(FLERR, "Fix lb/imb does not support triclinic boxes");
  if (domain->nonperiodic == 2)
    error->all(FLERR,
               "Fix lb/imb needs a box of fixed size: use boundary f or p, not shrink-wrapped "
               "(s or m), on every axis");

  char msg[512];
  try {
    units_ = std::make_unique<lbm::Units>(
        s_.tau > 0 ? lbm::Units::from_tau(s_.dx, s_.nu, s_.rho, s_.tau)
                   : lbm::Units::from_time_step(s_.dx, s_.nu, s_.rho, s_.dt_lb));
  } catch (const std::exception& e) {
    std::snprintf(msg, sizeof msg, "Illegal fix lb/imb command: %s", e.what());
    error->all(FLERR, msg);
  }

  // The lattice: whole cells of the box or the extent along every axis (one layer in 2D).
  set_lattice_window();
  const char* window = s_.have_extent ? "extent" : "box";
  for (int a = 0; a < domain->dimension; ++a) {
    const double length = lattice_length_[a];
    const long n = whole_cells(length, s_.dx);
    if (n < 1) {
      std::snprintf(msg, sizeof msg,
                    "Fix lb/imb: %s length %.9g along %c is not a whole number of cells of "
                    "dx = %.9g (%.9g cells): change dx or the %s",
                    window, length, "xyz"[a], s_.dx, length / s_.dx, window);
      error->all(FLERR, msg);
    }
    if (n > kMaxCellsPerAxis) {
      std::snprintf(msg, sizeof msg,
                    "Fix lb/imb: %s length %.9g along %c is %.6g cells of dx = %.9g, more than "
                    "%ld: increase dx",
                    window, length, "xyz"[a], length / s_.dx, s_.dx, kMaxCellsPerAxis);
      error->all(FLERR, msg);
    }
    if (n < comm->procgrid[a]) {
      std::snprintf(msg, sizeof msg,
                    "Fix lb/imb: %ld cells along %c cannot be split over %d processors", n,
                    "xyz"[a], comm -> procgrid[a]);
      error->all(FLERR, msg);
    }
    cells_[a] = int(n);
  }
  if (domain->dimension == 2) cells_[2] = 1;
  // The populations must fit in memory (one buffer of Q doubles per cell, spread over ranks).
  const double q = domain->dimension == 2 ? 9 : 19;
  const double bytes_per_rank =
      double(cells_[0]) * cells_[1] * cells_[2] * q * sizeof(double) / comm->nprocs;
  const double memory = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
  if (memory > 0 && bytes_per_rank > memory) {
    std::snprintf(msg, sizeof msg,
                  "Fix lb/imb: the lattice of %d x %d x %d cells needs %.3g GiB per rank, more "
                  "than the %.3g GiB of this machine: increase dx or use more ranks",
                  cells_[0], cells_[1], cells_[2], bytes_per_rank / 1073741824.0,
                  memory / 1073741824.0);
    error->all(FLERR, msg);
  }

  if (units_->tau() > kMaxTau) {
    std::snprintf(msg, sizeof msg,
                  "Illegal fix lb/imb command: tau = %.6g from nu = %g, dx = %g, dt_lb = %g "
                  "exceeds %g: the collision no longer relaxes towards equilibrium; use a smaller "
                  "dt_lb or a larger dx",
                  units_->tau(), s_.nu, s_.dx, units_->dt(), kMaxTau);
    error->all(FLERR, msg);
  }
  // LB steps must tile DEM steps exactly: dt_lb = substeps * dt.
  const double ratio = units_->dt() / update->dt;
  const long whole = std::lround(ratio);
  if (s_.substeps == 0) {
    if (whole < 1 || std::fabs(ratio - double(whole)) > 1e-6 * ratio) {
      std::snprintf(msg, sizeof msg,
                    "Fix lb/imb: the LB time step %.6g is not a whole multiple of the DEM "
                    "timestep %.6g (ratio %.6g): set dt_lb to N * %.6g, or change the timestep",
                    units_->dt(), update->dt, ratio, update->dt);
      error->all(FLERR, msg);
    }
    substeps_ = int(whole);
  } else {
    substeps_ = s_.substeps;
    if (std::fabs(ratio - s_.substeps) > 1e-6 * ratio) {
      std::snprintf(msg, sizeof msg,
                    "Fix lb/imb: substeps %d * DEM timestep %.6g != LB time step %.6g: use "
                    "substeps auto, or dt_lb %.6g",
                    s_.substeps, update->dt, units_->dt(), s_.substeps * update->dt);
      error->all(FLERR, msg);
    }
  }

  if (!fluid_) {
    body_force_lattice_ = body_force();
    create_fluid();
    for (int a = 0; a < 3; ++a) {
      created_boxlo_[a] = domain->boxlo[a];
      created_prd_[a] = domain->prd[a];
    }
  }
}

// The lattice's lower corner and lengths: the extent, checked against the box, or the box. Along
// a periodic axis the extent must span the box, else the lattice would not be periodic there.
// In 2D the extent's z pair is ignored: the lattice is one layer through the box.
void FixLbImb::set_lattice_window() {
  for (int a = 0; a < 3; ++a) {
    lattice_lo_[a] = domain->boxlo[a];
    lattice_length_[a] = domain->prd[a];
  }
  if (!s_.have_extent) return;
  char msg[512];
  const double tolerance = 1e-6 * s_.dx;
  for (int a = 0; a < domain->dimension; ++a) {
    const double lo = s_.extent[2 * a], hi = s_.extent[2 * a + 1];
    if (lo < domain->boxlo[a] - tolerance || hi > domain->boxhi[a] + tolerance) {
      std::snprintf(msg, sizeof msg,
                    "Fix lb/imb: extent %c = [%.9g, %.9g] is not inside the box [%.9g, %.9g]: "
                    "give bounds within the box",
                    "xyz"[a], lo, hi, domain -> boxlo[a], domain -> boxhi[a]);
      error->all(FLERR, msg);
    }
    if (domain->periodicity[a]) {
      if (lo > domain->boxlo[a] + tolerance || hi < domain->boxhi[a] - tolerance) {
        std::snprintf(msg, sizeof msg,
                      "Fix lb/imb: extent %c = [%.9g, %.9g] does not span the box [%.9g, %.9g], "
                      "which is periodic along %c: the lattice would not be periodic; use the "
                      "whole box along %c or a non-periodic boundary",
                      "xyz"[a], lo, hi, domain -> boxlo[a], domain -> boxhi[a], "xyz"[a], "xyz"[a]);
        error->all(FLERR, msg);
      }
      continue;  // the box's own bounds: the lattice wraps with it
    }
    lattice_lo_[a] = lo;
    lattice_length_[a] = hi - lo;
  }
}

// The block cuts along `axis`: LIGGGHTS's subdomain boundaries (comm->xsplit ...) as cell
// indices of the lattice, so that each rank owns the cells inside its subdomain. Every
// subdomain must hold at least one cell.
std::vector<int> FixLbImb::lattice_cuts(int axis) {
  const int blocks = comm->procgrid[axis];
  const double* split = axis == 0 ? comm->xsplit : (axis == 1 ? comm->ysplit : comm->zsplit);
  std::vector<int> planes{0};
  for (int k = 1; k < blocks; ++k) {
    const double position = domain->boxlo[axis] + split[k] * domain->prd[axis];
    const long cut = std::lround((position - lattice_lo_[axis]) / s_.dx);
    planes.push_back(int(std::clamp(cut, 0L, long(cells_[axis]))));
  }
  planes.push_back(cells_[axis]);
  for (int k = 0; k < blocks; ++k)
    if (planes[k + 1] <= planes[k]) {
      char msg[512];
      std::snprintf(msg, sizeof msg,
                    "Fix lb/imb: processor %d of %d along %c (subdomain %.9g to %.9g) holds no "
                    "cell of the lattice [%.9g, %.9g]: use fewer processors along %c or a wider "
                    "extent",
                    k + 1, blocks, "xyz"[axis],
                    domain -> boxlo[axis] + split[k] * domain -> prd[axis],
                    domain -> boxlo[axis] + split[k + 1] * domain -> prd[axis], lattice_lo_[axis],
                    lattice_lo_[axis] + lattice_length_[axis], "xyz"[axis]);
      error->all(FLERR, msg);
    }
  return std::vector<int>(planes.begin() + 1, planes.end() - 1);
}

// Body force density on the fluid in lattice units: `force`, plus the gravity of every fix
// gravity when buoyancy is on. Read at each run's setup, after every fix's init, so the fluid
// follows gravity defined after this fix, changed or removed between runs.
std::array<double, 3> FixLbImb::body_force() const {
  double g[3] = {s_.body_acceleration[0], s_.body_acceleration[1], s_.body_acceleration[2]};
  if (s_.buoyancy) {
    for (int i = 0; i < modify->nfix; ++i)
      if (!std::strcmp(modify->fix[i]->style, "gravity")) {
        double grav[3] = {0, 0, 0};
        static_cast<FixGravity*>(modify->fix[i])->get_gravity(grav);
        for (int a = 0; a < 3; ++a) g[a] += grav[a];
      }
  }
  std::array<double, 3> lattice{};
  for (int a = 0; a < domain->dimension; ++a) lattice[a] = units_->to_lattice_acceleration(g[a]);
  return lattice;
}

void FixLbImb::create_fluid() {
#ifdef _OPENMP
  // MPI ranks already occupy the cores: one lattice thread per rank unless OMP_NUM_THREADS says.
  if (comm->nprocs > 1 && !std::getenv("OMP_NUM_THREADS")) omp_set_num_threads(1);
#endif
  // The lattice block grid is LIGGGHTS's processor grid; lbm numbers blocks x fastest, so the
  // lattice communicator orders the ranks by their grid location.
  const int* loc = comm->myloc;
  const int* grid = comm->procgrid;
  const int block_rank = loc[0] + grid[0] * (loc[1] + grid[1] * loc[2]);
  MPI_Comm_split(world, 0, block_rank, &lattice_comm_);

  std::array<std::vector<int>, 3> cuts;
  std::array<bool, 3> periodic{};
  lbm::FaceSpecs faces;
  for (int a = 0; a < 3; ++a) {
    periodic[a] = domain->periodicity[a] != 0;
    if (a < domain->dimension && grid[a] > 1) cuts[a] = lattice_cuts(a);
    for (int side = 0; side < 2; ++side) {
      const Face& f = s_.faces[2 * a + side];
      const lbm::BoundaryType type =
          f.given ? f.type : (periodic[a] ? lbm::BoundaryType::periodic : lbm::BoundaryType::wall);
      if ((type == lbm::BoundaryType::periodic) != periodic[a]) {
        char msg[256];
        std::snprintf(msg, sizeof msg,
                      "Illegal fix lb/imb command: bc %s %s does not match the box, which is %s "
                      "along %c",
                      kFaceNames[2 * a + side], periodic[a] ? "non-periodic" : "periodic",
                      periodic[a] ? "periodic" : "not periodic", "xyz"[a]);
        error->all(FLERR, msg);
      }
      lbm::FaceSpec& spec = faces[2 * a + side];
      spec.type = type;
      for (int c = 0; c < 3; ++c) spec.velocity[c] = units_->to_lattice_velocity(f.value[c]);
      if (spec.type == lbm::BoundaryType::pressure)
        spec.density = units_->to_lattice_density(f.value[0]);
    }
  }

  lbm::CoupledFluidSetup setup;
  setup.dimension = domain->dimension;
  setup.fluid.tau = units_->tau();
  setup.fluid.collision = s_.collision;
  setup.fluid.magic = s_.magic;
  setup.fluid.smagorinsky = s_.les_cs;
  setup.fluid.force = body_force_lattice_;
  setup.fluid.guard_interval = 0;  // the fix runs the guard itself, every `guard` LB steps
  setup.faces = faces;
  setup.weighting = s_.weighting;
  setup.remap_tolerance = s_.remap_tolerance;  // in cells, as given
  setup.initial_density = units_->to_lattice_density(s_.init_pressure);
  for (int a = 0; a < 3; ++a)
    setup.initial_velocity[a] = units_->to_lattice_velocity(s_.init_velocity[a]);

  try {
    decomposition_ = std::make_unique<lbm::mpi::Decomposition>(cells_, cuts, periodic);
    lbm::mpi::Communicator lattice(lattice_comm_);
    fluid_ = lbm::make_coupled_fluid(setup, lattice, *decomposition_);
    if (!s_.restart_file.empty()) {
      lb_steps_ = fluid_->restore(s_.restart_file, checkpoint_scales());
      if (comm->me == 0 && screen)
        std::fprintf(screen, "fix lb/imb %s: fluid restored from %s at LB step %ld\n", id,
                     s_.restart_file.c_str(), lb_steps_);
    }
    if (s_.vtk_every > 0) {
      lbm::io::VtkGeometry geometry;
      for (int a = 0; a < 3; ++a) geometry.origin[a] = lattice_lo_[a] + 0.5 * s_.dx;
      geometry.spacing = s_.dx;
      vtk_ = std::make_unique<lbm::io::VtkSeriesWriter>(lattice, s_.vtk_dir, id, *decomposition_,
                                                        geometry);
    }
  } catch (const std::exception& e) {
    char msg[1024];
    std::snprintf(msg, sizeof msg, "Fix lb/imb: %s", e.what());
    error->all(FLERR, msg);
  }
  print_setup_table();
}

void FixLbImb::print_setup_table() {
  if (comm->me != 0) return;
  double u_max = 0;
  for (const Face& f : s_.faces)
    u_max = std::max(u_max, std::sqrt(f.value[0] * f.value[0] + f.value[1] * f.value[1] +
                                      f.value[2] * f.value[2]));
  const double cells = double(cells_[0]) * cells_[1] * cells_[2];
  const int q = domain->dimension == 2 ? 9 : 19;
  const double bytes = cells * q * 2 * sizeof(double);
  const double length = lattice_length_[0];
  for (FILE* out : {screen, logfile}) {
    if (!out) continue;
    std::fprintf(out, "fix lb/imb %s:\n", id);
    std::fprintf(out, "  lattice    %s, %d x %d x %d = %.0f cells, dx = %g\n",
                 fluid_->lattice_name(), cells_[0], cells_[1], cells_[2], cells, s_.dx);
    if (s_.have_extent)
      std::fprintf(out, "  extent     from (%g, %g, %g), lower corner of the lattice\n",
                   lattice_lo_[0], lattice_lo_[1], lattice_lo_[2]);
    std::fprintf(out, "  collision  %s%s, tau = %.6g, nu = %g, rho = %g\n",
                 s_.collision == lbm::CollisionModel::trt ? "TRT" : "BGK",
                 s_.les_cs > 0 ? " + Smagorinsky LES" : "", units_->tau(), s_.nu, s_.rho);
    std::fprintf(out, "  time       dt_lb = %.6g, substeps = %d DEM steps per LB step\n",
                 units_->dt(), substeps_);
    std::fprintf(out,
                 "  estimates  Ma = %.3g, Re = %.3g (boundary speed %g over lattice length %g)\n",
                 units_->mach(u_max), units_->reynolds(u_max, length), u_max, length);
    std::fprintf(out, "  memory     %.1f MB populations\n", bytes / 1048576.0);
    for (const auto& w : units_->warnings(
             u_max,
             lbm::Units::stable_tau_edge(s_.collision == lbm::CollisionModel::trt, s_.les_cs > 0)))
      std::fprintf(out, "  WARNING    %s\n", w.c_str());
  }
}

void FixLbImb::setup(int) {
  check_run_state();
  check_grain_density();
  const std::array<double, 3> force = body_force();
  if (force != body_force_lattice_) {
    body_force_lattice_ = force;
    fluid_->set_body_force(force);
  }
  build_sources();
  checked_step_ = -1;
  times_ = {};
  fluid_->set_timing(true);
  fluid_->reset_step_times();
  run_start_ = MPI_Wtime();
  run_first_lb_step_ = lb_steps_;
  add_held_forces();
}

// The guard at the end of every run, so a run never ends on an unchecked fluid; then where the
// run's time went.
void FixLbImb::post_run() {
  if (checked_step_ != lb_steps_) check_fluid();
  print_time_split(MPI_Wtime() - run_start_);
}

// The fix's time by part, averaged over the ranks, as seconds, % of the fix's time and % of the
// run's wall time (setup to the end of the run).
void FixLbImb::print_time_split(double run_seconds) {
  const lbm::CoupledFluid::StepTimes lattice = fluid_->step_times();
  double parts[9] = {lattice.bulk,
                     lattice.immersed_boundary,
                     times_.mapping,
                     times_.exchange,
                     lattice.halo_and_boundaries,
                     lattice.sources,
                     times_.guard,
                     times_.output,
                     run_seconds};
  double mean[9];
  MPI_Allreduce(parts, mean, 9, MPI_DOUBLE, MPI_SUM, world);
  for (double& m : mean) m /= comm->nprocs;
  double counts[2] = {double(times_.refreshed), double(times_.grains_mapped)};
  MPI_Allreduce(MPI_IN_PLACE, counts, 2, MPI_DOUBLE, MPI_SUM, world);
  const double steps = std::max(1.0, double(lb_steps_ - run_first_lb_step_) * comm->nprocs);
  if (comm->me != 0) return;
  static const char* const names[8] = {
      "bulk LB sweep",       "IMB sweep", "mapping grains", "exchange with DEM",
      "boundaries and halo", "sources",   "guard",          "output (VTK, checkpoint)"};
  double fix_total = 0;
  for (int k = 0; k < 8; ++k) fix_total += mean[k];
  const double run = mean[8];
  auto percent = [](double part, double whole) { return whole > 0 ? 100.0 * part / whole : 0.0; };
  for (FILE* out : {screen, logfile}) {
    if (!out) continue;
    std::fprintf(out, "fix lb/imb %s time split (mean over %d rank(s), %ld LB steps):\n", id,
                 comm->nprocs, lb_steps_ - run_first_lb_step_);
    std::fprintf(out, "  %-26s %10s %7s %7s\n", "part", "seconds", "% fix", "% run");
    for (int k = 0; k < 8; ++k)
      std::fprintf(out, "  %-26s %10.4g %7.2f %7.2f\n", names[k], mean[k],
                   percent(mean[k], fix_total), percent(mean[k], run));
    std::fprintf(out, "  %-26s %10.4g %7.2f %7.2f\n", "fix lb/imb total", fix_total, 100.0,
                 percent(fix_total, run));
    std::fprintf(out, "  %-26s %10.4g %7s %7.2f\n", "run (wall)", run, "", 100.0);
    std::fprintf(out,
                 "  mapping: %.1f grains mapped anew per LB step (rank mean); %.1f%% of the LB "
                 "steps kept every pack (remap_tolerance %g cells)\n",
                 counts[1] / steps, 100.0 * counts[0] / steps, s_.remap_tolerance);
  }
}

// Errors that depend on the box and the atoms: run at every setup.
void FixLbImb::check_run_state() {
  for (int a = 0; a < domain->dimension; ++a)
    if (domain->boxlo[a] != created_boxlo_[a] || domain->prd[a] != created_prd_[a]) {
      char msg[512];
      std::snprintf(msg, sizeof msg,
                    "Fix lb/imb: the box changed along %c since the lattice was made (%.9g to "
                    "%.9g, now %.9g to %.9g): the lattice cannot follow change_box; unfix %s and "
                    "define it again (restart its fluid from a checkpoint if needed)",
                    "xyz"[a], created_boxlo_[a], created_boxlo_[a] + created_prd_[a],
                    domain->boxlo[a], domain->boxhi[a], id);
      error->all(FLERR, msg);
    }
  double rmin = 1e300, rmax = 0;
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->mask[i] & groupbit) {
      rmin = std::min(rmin, atom->radius[i]);
      rmax = std::max(rmax, atom->radius[i]);
    }
  double all_min, all_max;
  MPI_Allreduce(&rmin, &all_min, 1, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(&rmax, &all_max, 1, MPI_DOUBLE, MPI_MAX, world);
  if (all_max == 0) return;  // no grains (yet)
  for (int a = 0; a < domain->dimension; ++a)
    if (2.0 * all_max * s_.radius_scale > lattice_length_[a]) {
      char msg[256];
      std::snprintf(msg, sizeof msg,
                    "Fix lb/imb: largest grain diameter %g (x radius_scale %g) exceeds the %s "
                    "length %g along %c",
                    2.0 * all_max, s_.radius_scale, s_.have_extent ? "extent" : "box",
                    lattice_length_[a], "xyz"[a]);
      error->all(FLERR, msg);
    }
  const double r_min_cells = all_min * s_.radius_scale / s_.dx;
  if (r_min_cells < 2.0) {
    char msg[256];
    std::snprintf(msg, sizeof msg,
                  "Fix lb/imb: smallest grain radius %g (x radius_scale %g) is %.3g cells; at "
                  "least 2 cells are needed: reduce dx",
                  all_min, s_.radius_scale, r_min_cells);
    error->all(FLERR, msg);
  }
  // A grain must fit in every subdomain it touches (its ghost copies come from the neighbours).
  for (int a = 0; a < domain->dimension; ++a) {
    if (comm->procgrid[a] == 1) continue;
    double width = domain->subhi[a] - domain->sublo[a], narrowest;
    MPI_Allreduce(&width, &narrowest, 1, MPI_DOUBLE, MPI_MIN, world);
    if (2.0 * all_max * s_.radius_scale > narrowest) {
      char msg[256];
      std::snprintf(msg, sizeof msg,
                    "Fix lb/imb: largest grain diameter %g (x radius_scale %g) exceeds the "
                    "narrowest subdomain %g along %c: use fewer processors along %c",
                    2.0 * all_max, s_.radius_scale, narrowest, "xyz"[a], "xyz"[a]);
      error->all(FLERR, msg);
    }
  }
  // Ghost atoms must reach every cell a grain covers on this rank.
  const double needed = all_max * s_.radius_scale + 2.0 * s_.dx;
  if (comm->cutghostuser < needed) comm->cutghostuser = needed;
}

// ---------------------------------------------------------------------------------------------
// Time stepping

// The lightest grain of the group against kMinDensityRatio, a warning (grains inserted during a
// run are checked at the next run's setup). 2D: the mass per thickness over pi r^2.
void FixLbImb::check_grain_density() {
  struct {
    double ratio;
    int tag;
  } lightest{std::numeric_limits<double>::max(), 0}, all;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double r = atom->radius[i];
    const double volume =
        domain->dimension == 2 ? kPi * r * r * s_.thickness : 4.0 / 3.0 * kPi * r * r * r;
    const double ratio = atom->rmass[i] / (s_.rho * volume);
    if (ratio < lightest.ratio) lightest = {ratio, int(atom->tag[i])};
  }
  MPI_Allreduce(&lightest, &all, 1, MPI_DOUBLE_INT, MPI_MINLOC, world);
  if (all.ratio >= kMinDensityRatio || comm->me != 0) return;
  char msg[512];
  std::snprintf(msg, sizeof msg,
                "Fix lb/imb: grain %d has rho_p/rho_f = %.4g, below %g: the explicit IMB coupling "
                "is unstable for grains lighter than the fluid (added-mass instability; "
                "doc/fix_lb_imb.txt): expect a blow-up or unphysical grain motion; make the "
                "grains at least as dense as rho = %g",
                all.tag, all.ratio, kMinDensityRatio, s_.rho);
  error->warning(FLERR, msg);
}

void FixLbImb::post_force(int) {
  if (update->ntimestep % substeps_ == 0) lattice_step();
  double t = MPI_Wtime();
  // Thermo prints the fluid: check it first, so no garbage is printed.
  if (update->ntimestep == output->next_thermo && checked_step_ != lb_steps_) check_fluid();
  lap(t, times_.guard);
  add_held_forces();
  lap(t, times_.exchange);
  if (s_.vtk_every > 0 && update->ntimestep % s_.vtk_every == 0) write_vtk();
  if (s_.checkpoint_every > 0 && update->ntimestep % s_.checkpoint_every == 0)
    write_checkpoint(checkpoint_name(s_.checkpoint_file));
  lap(t, times_.output);
}

// Adds the time since `since` to `bucket` and restarts the lap.
void FixLbImb::lap(double& since, double& bucket) {
  const double now = MPI_Wtime();
  bucket += now - since;
  since = now;
}

// One LB step: grains -> lattice, fluid step, IMB loads -> per-atom held forces. Ranks map the
// cells they own; ghost grains' partial loads are summed into their owners.
void FixLbImb::lattice_step() {
  double t = MPI_Wtime();
  update_source_values();
  map_grains();
  lap(t, times_.mapping);
  fluid_->step();
  ++lb_steps_;
  t = MPI_Wtime();  // the fluid times its own parts
  if (lb_steps_ % s_.guard_every == 0) check_fluid();
  lap(t, times_.guard);

  const int all = atom->nlocal + atom->nghost;
  for (int i = 0; i < all; ++i) std::fill(hydro_[i], hydro_[i] + kHydroValues, 0.0);
  // Lattice -> run units: force rho dx^(D+1)/dt^2 (2D: per unit thickness, times thickness);
  // torque one more dx.
  const double force_unit =
      units_->force_factor(domain->dimension) * (domain->dimension == 2 ? s_.thickness : 1.0);
  const auto& loads = fluid_->loads();
  for (std::size_t k = 0; k < loads.size(); ++k) {
    double* h = hydro_[grain_atom_[k]];
    for (int a = 0; a < 3; ++a) {
      h[a] = loads[k].force[a] * force_unit;
      h[3 + a] = loads[k].torque[a] * force_unit * s_.dx;
    }
  }
  comm->reverse_comm_fix(this);
  lap(t, times_.exchange);
}

// Every grain of the group once (its owned copy, or one ghost copy: atom->map), in lattice
// units: centre with cell centres at integers, radius scaled by radius_scale.
void FixLbImb::map_grains() {
  const int all = atom->nlocal + atom->nghost;
  const double to_cells = 1.0 / s_.dx;
  const double to_lattice_speed = units_->dt() / s_.dx;
  std::vector<lbm::imb::Particle> grains;
  grains.reserve(all);
  grain_atom_.clear();
  for (int i = 0; i < all; ++i) {
    if (!(atom->mask[i] & groupbit) || atom->map(atom->tag[i]) != i) continue;
    bool reaches_lattice = true;
    for (int a = 0; a < domain->dimension; ++a) {
      if (domain->periodicity[a]) continue;  // the lattice spans the box and wraps
      const double x = atom->x[i][a];
      if (x < domain->boxlo[a] - 0.5 * s_.dx || x > domain->boxhi[a] + 0.5 * s_.dx) {
        char msg[256];
        std::snprintf(msg, sizeof msg,
                      "Fix lb/imb: grain %d at %c = %g is outside the %s [%g, %g] by more "
                      "than half a cell (pushed through a wall?): reduce the time step or check "
                      "the walls' stiffness",
                      atom->tag[i], "xyz"[a], x, s_.have_extent ? "box" : "lattice",
                      domain->boxlo[a], domain->boxhi[a]);
        error->one(FLERR, msg);
      }
      // Outside an extent, a grain whose disc does not reach the lattice has no fluid.
      const double r = atom->radius[i] * s_.radius_scale;
      if (x + r <= lattice_lo_[a] || x - r >= lattice_lo_[a] + lattice_length_[a])
        reaches_lattice = false;
    }
    if (!reaches_lattice) continue;
    lbm::imb::Particle p;
    p.id = atom->tag[i];
    for (int a = 0; a < domain->dimension; ++a) {
      p.centre[a] = (atom->x[i][a] - lattice_lo_[a]) * to_cells - 0.5;
      p.velocity[a] = atom->v[i][a] * to_lattice_speed;
    }
    for (int a = 0; a < 3; ++a) p.angular_velocity[a] = atom->omega[i][a] * units_->dt();
    p.radius = atom->radius[i] * s_.radius_scale * to_cells;
    grains.push_back(p);
    grain_atom_.push_back(i);
  }
  try {
    fluid_->set_particles(std::move(grains));
    times_.refreshed += fluid_->refreshed_only() ? 1 : 0;
    times_.grains_mapped += fluid_->mapped_particles();
  } catch (const std::exception& e) {
    char msg[1024];
    std::snprintf(msg, sizeof msg, "Fix lb/imb: %s", e.what());
    error->one(FLERR, msg);
  }
}

// The guard, every `guard` LB steps, at thermo output and at the end of a run: one pass finds
// NaN, a density far from the reference or a runaway speed (lbm's guard), then the Mach number
// of the fastest cell is checked. Either stops the run with a last VTK dump.
void FixLbImb::check_fluid() {
  char msg[1024];
  checked_step_ = lb_steps_;
  double fastest = 0;
  try {
    fastest = fluid_->check_stability();
  } catch (const std::exception& e) {
    if (vtk_) write_vtk();
    std::snprintf(msg, sizeof msg, "Fix lb/imb: %s (LB step %ld, DEM step " BIGINT_FORMAT ")",
                  e.what(), lb_steps_, update->ntimestep);
    error->all(FLERR, msg);
  }
  const double mach = units_->mach(fastest * units_->velocity_factor());
  if (mach > kMaxMach) {
    if (vtk_) write_vtk();
    std::snprintf(
        msg, sizeof msg,
        "Fix lb/imb: Mach number %.3g exceeds %.2g at LB step %ld (DEM step " BIGINT_FORMAT
        "): the lattice cannot represent this flow; reduce dt_lb (tau) or the "
        "velocities",
        mach, kMaxMach, lb_steps_, update->ntimestep);
    error->all(FLERR, msg);
  }
  check_source_pressures();
}

// Each source's mean pressure against rho c_s^2: one warning per source and run above
// kMaxSourceDensityDeviation (the guard stops the run at its density limit).
void FixLbImb::check_source_pressures() {
  for (std::size_t k = 0; k < source_warned_.size(); ++k) {
    const double deviation = fluid_->source_mean_density(int(k)) - 1.0;
    if (std::fabs(deviation) <= kMaxSourceDensityDeviation || source_warned_[k]) continue;
    source_warned_[k] = true;
    if (comm->me != 0) continue;
    char msg[640];
    std::snprintf(msg, sizeof msg,
                  "Fix lb/imb: source %zu (region %s) mean pressure %.4g = %.3g rho c_s^2 (rho "
                  "c_s^2 = %.4g) at LB step %ld exceeds %g rho c_s^2: the weakly compressible "
                  "fluid's pressures and flow are off by about that fraction; lower the injection "
                  "rate or pressure, or reduce dt_lb (rho c_s^2 grows as 1/dt_lb^2)",
                  k, s_.sources[k].region.c_str(),
                  units_->pressure_of_lattice_density(1.0 + deviation), deviation, rho_cs2(),
                  lb_steps_, kMaxSourceDensityDeviation);
    error->warning(FLERR, msg);
  }
}

// rho c_s^2 in the run's pressure units: a pressure p changes the lattice density by p / rho c_s^2.
double FixLbImb::rho_cs2() const {
  return units_->pressure_of_lattice_density(2.0);
}

void FixLbImb::add_held_forces() {
  double** f = atom->f;
  double** torque = atom->torque;
  double local[3] = {0, 0, 0};
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(atom->mask[i] & groupbit)) continue;
    for (int a = 0; a < 3; ++a) {
      f[i][a] += hydro_[i][a];
      torque[i][a] += hydro_[i][3 + a];
      local[a] += hydro_[i][a];
    }
  }
  MPI_Allreduce(local, hydro_total_, 3, MPI_DOUBLE, MPI_SUM, world);
}

// Sources: the owned cells whose centres lie in each region, found at each run's setup.
void FixLbImb::build_sources() {
  if (s_.sources.empty()) return;
  const lbm::Box box = fluid_->owned_box();
  std::vector<lbm::FluidSource> sources;
  for (const Source& src : s_.sources) {
    const int index = domain->find_region(src.region.c_str());
    if (index < 0) {
      char msg[256];
      std::snprintf(msg, sizeof msg,
                    "Fix lb/imb: source region %s no longer exists (deleted after the fix was "
                    "defined): define it again or unfix %s",
                    src.region.c_str(), id);
      error->all(FLERR, msg);
    }
    Region* region = domain->regions[index];
    region->prematch();
    lbm::FluidSource out;
    out.kind = src.pressure ? lbm::FluidSource::Kind::pressure : lbm::FluidSource::Kind::rate;
    for (long z = box.lo[2]; z < box.hi[2]; ++z)
      for (long y = box.lo[1]; y < box.hi[1]; ++y)
        for (long x = box.lo[0]; x < box.hi[0]; ++x) {
          const double px = lattice_lo_[0] + (double(x) + 0.5) * s_.dx;
          const double py = lattice_lo_[1] + (double(y) + 0.5) * s_.dx;
          const double pz =
              domain->dimension == 2 ? 0.0 : lattice_lo_[2] + (double(z) + 0.5) * s_.dx;
          if (region->match(px, py, pz)) out.cells.push_back({int(x), int(y), int(z)});
        }
    long mine = long(out.cells.size());
    MPI_Allreduce(&mine, &out.total_cells, 1, MPI_LONG, MPI_SUM, world);
    if (out.total_cells == 0) {
      char msg[256];
      std::snprintf(msg, sizeof msg, "Fix lb/imb: source region %s contains no lattice cell",
                    src.region.c_str());
      error->all(FLERR, msg);
    }
    sources.push_back(std::move(out));
  }
  check_source_settings(sources);
  fluid_->set_sources(std::move(sources));
  update_source_values();
}

// A held pressure at or beyond the guard's density limit stops every run: an error; above
// kMaxSourceDensityDeviation a warning. A volume rate whose fluid, leaving the region freely,
// would cross its boundary faster than the Mach guard allows is an error: a closed region only
// raises its pressure instead. Resets the per-run warnings of check_source_pressures.
void FixLbImb::check_source_settings(const std::vector<lbm::FluidSource>& sources) {
  source_warned_.assign(s_.sources.size(), false);
  const double guard_limit = lbm::FluidConfig{}.guard_max_density_change;
  for (std::size_t k = 0; k < s_.sources.size(); ++k) {
    const Source& src = s_.sources[k];
    if (!src.pressure) {
      // Exit speed u = m / (rho0 S) of the lattice mass m added per LB step through the
      // surface S of a disc (sphere) of the region's cells, rho0 = 1.
      const double cells = double(sources[k].total_cells);
      const double surface = domain->dimension == 2 ? 2.0 * std::sqrt(kPi * cells)
                                                    : std::cbrt(36.0 * kPi * cells * cells);
      const double mass = std::fabs(src.value) * units_->dt() / cell_volume();
      const double mach = units_->mach(mass / surface * units_->velocity_factor());
      if (mach > kMaxMach) {
        char msg[640];
        std::snprintf(msg, sizeof msg,
                      "Fix lb/imb: source %zu (region %s) rate %g adds %.3g lattice mass per LB "
                      "step to %.0f cells: leaving through their boundary (about %.0f cells) it "
                      "would flow at Mach %.3g, above %g; lower the rate, enlarge the region or "
                      "reduce dt_lb",
                      k, src.region.c_str(), src.value, mass, cells, surface, mach, kMaxMach);
        error->all(FLERR, msg);
      }
      continue;
    }
    const double deviation = std::fabs(src.value) / rho_cs2();
    if (deviation <= kMaxSourceDensityDeviation) continue;
    char msg[640];
    std::snprintf(msg, sizeof msg,
                  "Fix lb/imb: source %zu (region %s) pressure %g = %.3g rho c_s^2 (rho c_s^2 = "
                  "%.4g = rho dx^2 / (3 dt_lb^2)) %s %g rho c_s^2%s; lower the pressure or reduce "
                  "dt_lb",
                  k, src.region.c_str(), src.value, deviation, rho_cs2(),
                  deviation >= guard_limit ? "reaches the guard's density limit" : "exceeds",
                  deviation >= guard_limit ? guard_limit : kMaxSourceDensityDeviation,
                  deviation >= guard_limit
                      ? ": the guard would stop the run"
                      : ": the weakly compressible fluid's pressures and flow are off by about "
                        "that fraction");
    if (deviation >= guard_limit) error->all(FLERR, msg);
    if (comm->me == 0) error->warning(FLERR, msg);
    source_warned_[k] = true;  // check_source_pressures would repeat it
  }
}

// Source values of the current time: pressures follow their ramps; a volume rate q [m^3/s]
// (2D: per thickness) adds q dt_lb / V_cell of lattice mass per LB step.
void FixLbImb::update_source_values() {
  const double elapsed = double(lb_steps_) * units_->dt();
  for (std::size_t k = 0; k < s_.sources.size(); ++k) {
    const Source& src = s_.sources[k];
    if (src.pressure) {
      const double ramp = src.ramp > 0 ? std::min(1.0, elapsed / src.ramp) : 1.0;
      fluid_->set_source_value(int(k), units_->to_lattice_density(src.value * ramp));
    } else {
      fluid_->set_source_value(int(k), src.value * units_->dt() / cell_volume());
    }
  }
}

// Volume of one lattice cell in the run's units (2D: dx^2 times the thickness).
double FixLbImb::cell_volume() const {
  return domain->dimension == 2 ? s_.dx * s_.dx * s_.thickness : s_.dx * s_.dx * s_.dx;
}

// ---------------------------------------------------------------------------------------------
// Output

void FixLbImb::write_vtk() {
  // lbm_lib works in lattice units; ParaView gets the run's physical units.
  std::vector<lbm::io::FieldView> fields = fluid_->output_fields();
  const lbm::Box box = fluid_->owned_box();
  const std::size_t n =
      std::size_t((box.hi[0] - box.lo[0]) * (box.hi[1] - box.lo[1]) * (box.hi[2] - box.lo[2]));
  for (lbm::io::FieldView& field : fields) {
    double scale = 1.0;
    if (field.name == "density") scale = s_.rho;
    if (field.name == "pressure") scale = units_->pressure_factor();
    if (field.name == "velocity") scale = units_->velocity_factor();
    if (scale == 1.0) continue;
    std::vector<double>& buffer = vtk_buffers_[field.name == "density"    ? 0
                                               : field.name == "pressure" ? 1
                                                                          : 2];
    const std::size_t count = n * std::size_t(field.stride_x);
    buffer.assign(field.components[0], field.components[0] + count);
    for (double& v : buffer) v *= scale;
    for (std::size_t c = 0; c < field.components.size(); ++c)
      field.components[c] = buffer.data() + (field.components[c] - field.components[0]);
  }
  try {
    vtk_->write(update->ntimestep,
                update->atime + (update->ntimestep - update->atimestep) * update->dt, fields);
  } catch (const std::exception& e) {
    char msg[1024];
    std::snprintf(msg, sizeof msg, "Fix lb/imb: vtk output failed: %s", e.what());
    error->all(FLERR, msg);
  }
}

std::string FixLbImb::checkpoint_name(const std::string& pattern) const {
  const auto star = pattern.find('*');
  if (star == std::string::npos) return pattern;
  return pattern.substr(0, star) + std::to_string(update->ntimestep) + pattern.substr(star + 1);
}

// The scales and the lattice's place a checkpoint records and a restart must match.
lbm::io::UnitParameters FixLbImb::checkpoint_scales() const {
  return {
      s_.dx, units_->dt(), s_.rho, units_->tau(), {lattice_lo_[0], lattice_lo_[1], lattice_lo_[2]}};
}

void FixLbImb::write_checkpoint(const std::string& path) {
  try {
    fluid_->checkpoint(path, checkpoint_scales());
  } catch (const std::exception& e) {
    char msg[1024];
    std::snprintf(msg, sizeof msg, "Fix lb/imb: checkpoint failed: %s", e.what());
    error->all(FLERR, msg);
  }
}

double FixLbImb::compute_vector(int n) {
  switch (n) {
    case kFluidMass:
      return fluid_->mass() * s_.rho * cell_volume();
    case kMaxVelocity:
      return fluid_->max_speed() * units_->velocity_factor();
    case kMaxMachNumber:
      return units_->mach(fluid_->max_speed() * units_->velocity_factor());
    case kForceX:
    case kForceY:
    case kForceZ:
      return hydro_total_[n - kForceX];
    case kLbSteps:
      return double(lb_steps_);
    case kVelocityX:
    case kVelocityY:
    case kVelocityZ: {
      const double cells = double(cells_[0]) * cells_[1] * cells_[2];
      return fluid_->momentum()[n - kVelocityX] / cells * units_->velocity_factor();
    }
    case kOutflowVolume:  // mass out through the open faces / rho_f
      return fluid_->boundary_outflow() * cell_volume();
    default:
      break;
  }
  const int source = (n - kFixedEntries) / 2;
  if ((n - kFixedEntries) % 2 == 0)  // injected volume: mass added / rho_f
    return fluid_->source_mass_added(source) * cell_volume();
  return units_->pressure_of_lattice_density(fluid_->source_mean_density(source));
}

double FixLbImb::memory_usage() {
  const double q = domain->dimension == 2 ? 9 : 19;
  double cells = 0;
  if (fluid_) {
    const lbm::Box box = fluid_->owned_box();
    cells = double(box.hi[0] - box.lo[0]) * (box.hi[1] - box.lo[1]) * (box.hi[2] - box.lo[2]);
  }
  return double(atom->nmax) * kHydroValues * sizeof(double) + 2.0 * q * cells * sizeof(double);
}

// ---------------------------------------------------------------------------------------------
// Per-atom held forces: migrate with atoms, sum ghost contributions into owners, restart.

void FixLbImb::grow_arrays(int nmax) {
  memory->grow(hydro_, nmax, kHydroValues, "lb/imb:hydro");
  array_atom = hydro_;
}

void FixLbImb::copy_arrays(int i, int j, int) {
  std::copy(hydro_[i], hydro_[i] + kHydroValues, hydro_[j]);
}

void FixLbImb::set_arrays(int i) {
  std::fill(hydro_[i], hydro_[i] + kHydroValues, 0.0);
}

int FixLbImb::pack_exchange(int i, double* buf) {
  std::copy(hydro_[i], hydro_[i] + kHydroValues, buf);
  return kHydroValues;
}

int FixLbImb::unpack_exchange(int nlocal, double* buf) {
  std::copy(buf, buf + kHydroValues, hydro_[nlocal]);
  return kHydroValues;
}

int FixLbImb::pack_restart(int i, double* buf) {
  buf[0] = kHydroValues + 1;
  std::copy(hydro_[i], hydro_[i] + kHydroValues, buf + 1);
  return kHydroValues + 1;
}

void FixLbImb::unpack_restart(int nlocal, int nth) {
  double** extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; ++i) m += int(extra[nlocal][m]);
  std::copy(&extra[nlocal][m + 1], &extra[nlocal][m + 1] + kHydroValues, hydro_[nlocal]);
}

int FixLbImb::size_restart(int) {
  return kHydroValues + 1;
}
int FixLbImb::maxsize_restart() {
  return kHydroValues + 1;
}

// LIGGGHTS 3.8's Comm::reverse_comm_fix multiplies the return value by the atom count for its
// message sizes: return the values per atom, not the total (unlike LAMMPS).
int FixLbImb::pack_reverse_comm(int n, int first, double* buf) {
  int m = 0;
  for (int i = first; i < first + n; ++i)
    for (int k = 0; k < kHydroValues; ++k) buf[m++] = hydro_[i][k];
  return kHydroValues;
}

void FixLbImb::unpack_reverse_comm(int n, int* list, double* buf) {
  int m = 0;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < kHydroValues; ++k) hydro_[list[i]][k] += buf[m++];
}

// Global restart state: the LB step count and the fluid checkpoint written beside it.
void FixLbImb::write_restart(FILE* fp) {
  const std::string path =
      std::string("lbm_") + id + "_" + std::to_string(update->ntimestep) + ".chk";
  write_checkpoint(path);
  if (comm->me != 0) return;
  char name[512] = {0};
  std::snprintf(name, sizeof name, "%s", path.c_str());
  const int size = int(sizeof(double) + sizeof name);
  const double steps = double(lb_steps_);
  std::fwrite(&size, sizeof(int), 1, fp);
  std::fwrite(&steps, sizeof(double), 1, fp);
  std::fwrite(name, sizeof name, 1, fp);
}

// The fluid continues from the checkpoint named in the restart file (its step count with it),
// unless the input gives its own `restart` file.
void FixLbImb::restart(char* buf) {
  if (s_.restart_file.empty()) s_.restart_file = buf + sizeof(double);
}
