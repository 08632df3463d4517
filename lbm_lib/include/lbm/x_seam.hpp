// The periodic x seam in the bulk sweep, for a block whose x axis wraps onto itself (periodic,
// not decomposed) and whose ghosts need only the crossing populations. In a shift step the sweep
// reads a population that crosses x = 0 or x = nx from its periodic image (x = nx - 1 for the
// ghost x = -1, x = 0 for x = nx) instead of the ghost, and writes the populations that leave
// through x = nx or x = -1 to their images too, where the next (local) step reads them
// (collide_stream with RowSpans::seam_reads): the ghost fill leaves x out in both steps, which
// saves a pass that touches two cache lines per row and population. Safe in place: an image slot
// is read and written only by the one seam cell that also owns it in the AA pattern (the cell
// that would update it is a ghost).
//
// XSeam owns all of it: which populations each row reads from its images, the x ghost copies of
// the rows next to seam cells the sweep skips, and whether the images are current; Solver::step
// asks it for the ghost fill of each step (fill) and tells it when the step ends (end_step) and
// when anything else wrote populations (populations_written).
#ifndef LBM_X_SEAM_HPP
#define LBM_X_SEAM_HPP

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "lbm/block.hpp"
#include "lbm/halo.hpp"
#include "lbm/kernel.hpp"

namespace lbm {

template <class L, class T>
class XSeam {
 public:
  // On for the default periodic fill of a periodic x whose ghosts need only the crossing
  // populations (extrapolated faces read whole ghost cells before the sweep: there the fill wraps
  // x); `periodic[1]`, `[2]`: whether the y and z ghost rows hold neighbour state.
  void configure(const std::array<bool, 3>& periodic, GhostPopulations populations) {
    on_ = periodic[0] && populations == GhostPopulations::crossing;
    periodic_rows_ = periodic;
    yz_fill_.reset();
    if (on_)
      yz_fill_ = std::make_unique<PeriodicGhostFill<L, T>>(
          std::array<bool, 3>{false, periodic[1], periodic[2]}, GhostPopulations::crossing);
    images_current_ = false;
  }
  // Off: a custom ghost fill (e.g. a halo exchange) wraps x itself.
  void turn_off() { configure({false, false, false}, GhostPopulations::crossing); }
  bool on() const { return on_; }

  // A sweep pulls across x for cells the seam does not serve: the x fill runs every step.
  void fill_x_every_step() { fill_x_every_step_ = true; }

  // After the fluid spans were rebuilt from the flags: marks per row in `spans.seam_reads` the
  // populations a shift step reads from their images (a wall ghost row or a solid ghost cell
  // leaves the ghost to the boundaries) and lists the x ghost copies of the rows within one cell
  // (in y and z, periodic rows wrapping) of a seam cell that is neither swept nor solid (an
  // IMB-covered cell).
  void build(const Block<L, T>& block, RowSpans& spans) {
    static_assert(L::Q <= 32, "one bit per population");
    images_current_ = false;
    copies_.clear();
    spans.seam_reads.clear();
    if (!on_) return;
    const int n[3] = {block.nx(), block.ny(), block.nz()};
    const Index rows = spans.rows();
    spans.seam_reads.assign(static_cast<std::size_t>(rows), 0);
    std::vector<bool> open_seam(static_cast<std::size_t>(rows), false);
    const std::uint8_t* flags = block.flags();
    for (int z = 0; z < n[2]; ++z)
      for (int y = 0; y < n[1]; ++y) {
        const Index r = y + Index(n[1]) * z;
        for (int q = 0; q < L::Q; ++q) {
          const int cx = L::c[q][0], ys = y - L::c[q][1], zs = z - L::c[q][2];
          const bool row_y = (ys >= 0 && ys < n[1]) || periodic_rows_[1];
          const bool row_z = (zs >= 0 && zs < n[2]) || periodic_rows_[2];
          if (cx != 0 && row_y && row_z && flags[block.index(cx > 0 ? -1 : n[0], ys, zs)] != solid)
            spans.seam_reads[r] |= 1u << q;
        }
        for (const int x : {0, n[0] - 1}) {
          bool swept = flags[block.index(x, y, z)] == solid;
          for (Index k = spans.row_begin[r]; k < spans.row_begin[r + 1]; ++k)
            swept = swept || (spans.spans[k].x0 <= x && x < spans.spans[k].x1);
          if (!swept) open_seam[static_cast<std::size_t>(r)] = true;
        }
      }
    auto wrap = [](int i, int m, bool periodic) { return periodic ? (i + m) % m : i; };
    for (int z = 0; z < n[2]; ++z)
      for (int y = 0; y < n[1]; ++y) {
        bool near = false;
        for (int dz = L::D == 3 ? -1 : 0; dz <= (L::D == 3 ? 1 : 0); ++dz)
          for (int dy = -1; dy <= 1; ++dy) {
            const int yy = wrap(y + dy, n[1], periodic_rows_[1]);
            const int zz = wrap(z + dz, n[2], periodic_rows_[2]);
            if (yy >= 0 && yy < n[1] && zz >= 0 && zz < n[2])
              near = near || open_seam[static_cast<std::size_t>(yy + Index(n[1]) * zz)];
          }
        if (!near) continue;
        for (int q = 0; q < L::Q; ++q) {
          const int cx = L::c[q][0];
          if (cx != 0)
            copies_.push_back({block.index(cx > 0 ? -1 : n[0], y, z),
                               block.index(cx > 0 ? n[0] - 1 : 0, y, z), q});
        }
      }
  }
  // Whether some rows get their x ghosts copied before each step (see build).
  bool copies_ghosts() const { return !copies_.empty(); }

  // The ghost fill of one step: where the sweep serves x, the ghost copies of the rows next to
  // skipped seam cells (as PeriodicGhostFill would make them) and then the fill without x;
  // otherwise `full_fill`.
  void fill(Block<L, T>& block, GhostFill<L, T>& full_fill) const {
    if (!skips_x_fill(block)) {
      full_fill.fill(block);
      return;
    }
    for (const GhostCopy& c : copies_) block.src(c.q)[c.ghost] = block.src(c.q)[c.source];
    yz_fill_->fill(block);
  }

  // Before the swap: whether this step's sweep wrote every image the next (local) step reads.
  void end_step(const Block<L, T>& block) {
    images_current_ = on_ && block.shift_step() && !fill_x_every_step_;
  }
  // Populations were written outside the sweep: the next step fills the x ghosts.
  void populations_written() { images_current_ = false; }

 private:
  // A shift step reads the images itself; a local step reads those the shift step before it
  // wrote, unless anything wrote populations since.
  bool skips_x_fill(const Block<L, T>& block) const {
    return on_ && !fill_x_every_step_ && (block.shift_step() || images_current_);
  }

  // One population of one x ghost, copied from its periodic source (in src terms).
  struct GhostCopy {
    Index ghost, source;
    int q;
  };

  bool on_ = false;
  std::array<bool, 3> periodic_rows_{};
  std::unique_ptr<GhostFill<L, T>> yz_fill_;  // the fill without x
  std::vector<GhostCopy> copies_;
  bool fill_x_every_step_ = false;
  bool images_current_ = false;
};

}  // namespace lbm

#endif
