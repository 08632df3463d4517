/* fix lb/imb: a lattice Boltzmann fluid (lbm_lib) coupled to the grains of a LIGGGHTS run by
   the Noble-Torczynski immersed moving boundary. Doc page: doc/fix_lb_imb.txt. */
#ifdef FIX_CLASS

// clang-format off
FixStyle(lb/imb,FixLbImb)
// clang-format on

#else

#ifndef BPLBM_FIX_LB_IMB_H
#define BPLBM_FIX_LB_IMB_H

#include <mpi.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "fix.h"
#include "lbm/boundary.hpp"
#include "lbm/collision.hpp"
#include "lbm/imb/solid_operator.hpp"
#include "lbm/io/checkpoint.hpp"

namespace lbm {
class CoupledFluid;
struct FluidSource;
class Units;
namespace io {
class VtkSeriesWriter;
}
namespace mpi {
class Decomposition;
}
}  // namespace lbm

namespace LAMMPS_NS {

class FixLbImb : public Fix {
 public:
  FixLbImb(class LAMMPS*, int, char**);
  ~FixLbImb() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  void post_run() override;
  double compute_vector(int) override;
  double memory_usage() override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double*) override;
  int unpack_exchange(int, double*) override;
  int pack_restart(int, double*) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  int pack_reverse_comm(int, int, double*) override;
  void unpack_reverse_comm(int, int*, double*) override;
  void write_restart(FILE*) override;
  void restart(char*) override;

  // Physical settings of the fix, as parsed (SI or the run's units).
  struct Face {
    bool given = false;  // else periodic if the box is, else wall
    lbm::BoundaryType type = lbm::BoundaryType::wall;
    double value[3] = {0, 0, 0};
  };
  struct Source {
    std::string region;
    bool pressure = true;  // else a volume rate
    double value = 0;      // pressure [Pa] or volume rate [m^3/s]
    double ramp = 0;       // pressure ramp time [s], 0 = at once
  };
  struct Settings {
    double dx = 0, nu = 0, rho = 0, tau = 0, dt_lb = 0;
    lbm::CollisionModel collision = lbm::CollisionModel::trt;  // BENCHMARKS.md: less drag error
    double magic = 3.0 / 16.0;
    double les_cs = 0;
    lbm::imb::Weighting weighting = lbm::imb::Weighting::noble_torczynski;
    int substeps = 0;  // 0 = auto
    Face faces[6];
    double body_acceleration[3] = {0, 0, 0};
    bool buoyancy = true;
    std::vector<Source> sources;
    double radius_scale = 1;
    double remap_tolerance = 0;  // cells a grain may move before it is mapped again
    double init_velocity[3] = {0, 0, 0};
    double init_pressure = 0;
    int vtk_every = 0;
    std::string vtk_dir;
    int checkpoint_every = 0;
    std::string checkpoint_file;
    std::string restart_file;
    double thickness = 1;
    int guard_every = 10;
    bool have_extent = false;               // else the lattice fills the box
    double extent[6] = {0, 0, 0, 0, 0, 0};  // xlo xhi ylo yhi zlo zhi (z ignored in 2D)
  };

 private:
  void parse(int narg, char** arg);
  void create_fluid();
  std::array<double, 3> body_force() const;
  void print_setup_table();
  void lattice_step();
  void map_grains();
  void check_fluid();
  void check_grain_density();
  void check_source_settings(const std::vector<lbm::FluidSource>& sources);
  void check_source_pressures();
  double rho_cs2() const;
  void add_held_forces();
  void build_sources();
  void update_source_values();
  double cell_volume() const;
  void write_vtk();
  void write_checkpoint(const std::string& path);
  lbm::io::UnitParameters checkpoint_scales() const;
  std::string checkpoint_name(const std::string& pattern) const;
  void check_run_state();
  void set_lattice_window();
  std::vector<int> lattice_cuts(int axis);
  void print_time_split(double run_seconds);
  static void lap(double& since, double& bucket);

  Settings s_;
  std::unique_ptr<lbm::Units> units_;
  std::array<int, 3> cells_{1, 1, 1};
  double lattice_lo_[3] = {0, 0, 0};  // lower corner of the lattice: the extent's, or boxlo
  double lattice_length_[3] = {0, 0, 0};
  int substeps_ = 1;
  std::unique_ptr<lbm::mpi::Decomposition> decomposition_;
  MPI_Comm lattice_comm_ = MPI_COMM_NULL;
  std::unique_ptr<lbm::CoupledFluid> fluid_;
  std::unique_ptr<lbm::io::VtkSeriesWriter> vtk_;
  std::vector<double> vtk_buffers_[3];  // density, pressure, velocity in physical units
  long lb_steps_ = 0;
  std::vector<int> grain_atom_;  // atom index of each grain given to the fluid
  double** hydro_ = nullptr;     // per atom: force (3), torque (3), physical units, held
  double hydro_total_[3] = {0, 0, 0};
  std::array<double, 3> body_force_lattice_{0, 0, 0};
  double created_boxlo_[3] = {0, 0, 0};  // the box the lattice was made for
  double created_prd_[3] = {0, 0, 0};
  long checked_step_ = -1;           // LB step of the last guard check
  std::vector<bool> source_warned_;  // per source: pressure warning given in this run
  struct Times {  // wall seconds of this run by part (the fluid times its step itself)
    double mapping = 0, exchange = 0, guard = 0, output = 0;
    long refreshed = 0;      // mappings that kept every pack (velocities refreshed only)
    long grains_mapped = 0;  // grains mapped anew, summed over the mappings
  } times_;
  double run_start_ = 0;
  long run_first_lb_step_ = 0;  // lb_steps_ at this run's setup
};

}  // namespace LAMMPS_NS

#endif
#endif
