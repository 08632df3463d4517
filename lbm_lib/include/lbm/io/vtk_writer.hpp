// VTK XML output of block fields for ParaView, through the VTK library.
//
// Every step writes either
//   pieces:      <dir>/<name>_<step>.pvti and one binary zlib-compressed piece per rank,
//                <dir>/<name>_<step>/<name>_<step>_r<rank>.vti (no gathering), or
//   single_file: <dir>/<name>_<step>.vti, gathered on rank 0 (small runs only),
// and rewrites <dir>/<name>.pvd, the time series ParaView opens as one object.
//
// Each lattice node is a VTK cell (cell data), centred on the node: the image origin is the
// node (0,0,0) position minus half a spacing, so pieces tile without gaps. A 2D lattice
// (global z size 1) is one cell thick in the file.
//
// Crash safety: every file is written to "<file>.tmp", flushed and renamed; the .pvd is
// rewritten (atomically) only after all pieces and the .pvti of a step exist, so it lists
// only complete steps. An existing .pvd is continued: writing step s drops the entries of
// steps >= s (left by a run that went further before a crash and is restarted from s).
#ifndef LBM_IO_VTK_WRITER_HPP
#define LBM_IO_VTK_WRITER_HPP

#include <array>
#include <string>
#include <vector>

#include "lbm/io/field_view.hpp"
#include "lbm/mpi/communicator.hpp"
#include "lbm/mpi/decomposition.hpp"

namespace lbm::io {

enum class VtkLayout { pieces, single_file };

struct VtkGeometry {
  std::array<double, 3> origin{0.0, 0.0, 0.0};  // position of lattice node (0, 0, 0)
  double spacing = 1.0;                         // lattice spacing dx
};

class VtkSeriesWriter {
 public:
  // Collective over `comm`, whose rank r owns decomposition.box(r). Throws
  // std::runtime_error naming `directory` if it does not exist or is not a directory, and
  // std::invalid_argument if the decomposition does not have comm.size() blocks.
  VtkSeriesWriter(const mpi::Communicator& comm, std::string directory, std::string name,
                  const mpi::Decomposition& decomposition, VtkGeometry geometry = {},
                  VtkLayout layout = VtkLayout::pieces);

  // Collective: writes `fields` (all ranks pass the same names, in the same order) as output
  // step `step` at physical time `time`, then updates the .pvd. Returns the path of the
  // step's top file (.pvti or .vti). Throws std::runtime_error naming the file that could
  // not be written (on every rank).
  std::string write(long step, double time, const std::vector<FieldView>& fields);

  std::string pvd_path() const;

 private:
  struct Entry {
    long step;
    double time;
    std::string file;  // relative to the directory
  };

  std::string step_name(long step) const;
  void write_piece(long step, const std::vector<FieldView>& fields) const;
  std::string write_pvti(long step, const std::vector<FieldView>& fields) const;
  std::string write_single(long step, const std::vector<FieldView>& fields) const;
  void write_pvd() const;
  void read_existing_pvd();

  mpi::Communicator comm_;
  std::string directory_;
  std::string name_;
  mpi::Decomposition decomposition_;
  VtkGeometry geometry_;
  VtkLayout layout_;
  std::vector<Entry> entries_;
};

}  // namespace lbm::io

#endif
