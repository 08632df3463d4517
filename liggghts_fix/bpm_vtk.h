// ParaView output of fix bpm/bond, free of LIGGGHTS: cracks and intact bonds as VTK XML PolyData
// made by VTK's own writer (binary, zlib-compressed), written as .pvd time series through
// lbm::io::write_file_atomically (a reader sees whole files only).
#ifndef BPLBM_BPM_VTK_H
#define BPLBM_BPM_VTK_H

#include <string>
#include <vector>

#include "bpm_cracks.h"

namespace bplbm::bpm {

// An intact bond as the line between its atoms' centres (nearest images).
struct BondLine {
  int tag_a, tag_b;
  double a[3], b[3];
};

// A grain (particle) at its centre.
struct Grain {
  int id, type;
  double x[3], v[3];
  double radius;
  int intact_bonds;
};

// Grains as vertices at their centres, point data id, type, radius, velocity, intact_bonds.
// Returns the .vtp file's bytes.
std::string grain_polydata(const std::vector<Grain>& grains);

// The breaks as line segments across the broken contact: centred on the contact point,
// perpendicular to the contact normal (2D: in the xy plane; 3D: along n x z, or n x x where n is
// along z), as long as the contact width. Cell data: mode (2 tension, 3 shear), step, time,
// width, id_a, id_b. Returns the .vtp file's bytes.
std::string crack_polydata(const std::vector<Break>& breaks, int dimension);

// Intact bonds as lines between the atom centres, cell data id_a, id_b. Returns the bytes.
std::string bond_polydata(const std::vector<BondLine>& bonds);

// A time series of .vtp files, base_<step>.vtp, listed in base.pvd. Writing a step drops the
// entries of that step and later ones (a rewritten end-of-run step, or a run continued from an
// earlier step). Throws std::runtime_error naming the file on a write failure.
class PvdSeries {
 public:
  // `path` names the series: a trailing ".vtp" or ".pvd" is dropped to give the base.
  explicit PvdSeries(const std::string& path);
  const std::string& base() const { return base_; }
  std::string pvd_path() const { return base_ + ".pvd"; }
  // Writes base_<step>.vtp with `bytes`, then the updated .pvd; returns the .vtp's path.
  std::string write(long step, double time, const std::string& bytes);

 private:
  struct Entry {
    long step;
    double time;
    std::string file;  // relative to the .pvd's directory
  };
  static std::string collection_xml(const std::vector<Entry>& entries);

  std::string base_;
  std::vector<Entry> entries_;
};

}  // namespace bplbm::bpm

#endif
