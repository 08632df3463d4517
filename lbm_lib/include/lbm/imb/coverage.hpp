// The covered-cell map of the immersed moving boundary: which lattice cells the particles cover,
// by how much, and for which particle. Rebuilt at each coupling step in O(covered cells): every
// particle (and each periodic image that reaches into the lattice) visits only the cells of its
// bounding box, and only cells with a non-zero fraction are stored.
//
// Geometry convention: cell (i, j, k) is the unit square/cube centred at (i, j, k), i.e. it spans
// [i - 1/2, i + 1/2] per axis, for 0 <= i < size[0] etc. A periodic axis of length L identifies x
// with x + L.
#ifndef LBM_IMB_COVERAGE_HPP
#define LBM_IMB_COVERAGE_HPP

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "lbm/imb/particle.hpp"
#include "lbm/imb/solid_fraction.hpp"

namespace lbm::imb {

// The lattice the particles are mapped onto: cells per axis and which axes are periodic.
// In 2D size[2] must be 1.
struct Domain {
  std::array<int, 3> size{1, 1, 1};
  std::array<bool, 3> periodic{false, false, false};
};

// One particle's part of one covered cell.
struct CellShare {
  int particle;               // index into the particle list given to build()
  double fraction;            // eps_n, after capping the cell total at 1
  std::array<double, 3> arm;  // x_cell - x_p (x_p of the periodic image that covers the cell)
};

// A covered cell: its coordinates, total solid fraction eps = sum_n eps_n (<= 1) and its shares
// shares()[first, first + count).
struct CoveredCell {
  std::array<int, 3> cell;
  double fraction;
  int first;
  int count;
};

// Cells i_begin <= i < i_end of row (j, k) are covered (in increasing j, k, i order).
struct RowSpan {
  int j, k;
  int i_begin, i_end;
};

template <int D>
class Coverage {
  static_assert(D == 2 || D == 3, "Coverage: D must be 2 or 3");

 public:
  // Maps the particles onto the domain, replacing the previous map.
  void build(const Domain& domain, const std::vector<Particle>& particles) {
    check_domain(domain);
    raw_.clear();
    for (int p = 0; p < static_cast<int>(particles.size()); ++p) {
      check_particle(domain, particles[p]);
      add_images(domain, particles[p], p);
    }
    std::sort(raw_.begin(), raw_.end(), [](const Raw& a, const Raw& b) {
      return a.key != b.key ? a.key < b.key : a.share.particle < b.share.particle;
    });
    group_cells();
    build_spans();
  }

  const std::vector<CoveredCell>& cells() const { return cells_; }
  const std::vector<CellShare>& shares() const { return shares_; }
  const std::vector<RowSpan>& spans() const { return spans_; }
  bool empty() const { return cells_.empty(); }

 private:
  struct Raw {
    std::int64_t key;  // i + nx (j + ny k): sorts cells by row, x fastest
    std::array<int, 3> cell;
    CellShare share;
  };

  static void check_domain(const Domain& domain) {
    for (int d = 0; d < 3; ++d)
      if (domain.size[d] < 1)
        throw std::invalid_argument("imb::Coverage: domain size[" + std::to_string(d) +
                                    "] = " + std::to_string(domain.size[d]) + ", must be >= 1");
    if (D == 2 && domain.size[2] != 1)
      throw std::invalid_argument("imb::Coverage<2>: domain size[2] = " +
                                  std::to_string(domain.size[2]) + ", must be 1 in 2D");
  }

  static void check_particle(const Domain& domain, const Particle& p) {
    const std::string who = "imb::Coverage: particle id " + std::to_string(p.id);
    if (!(p.radius > 0.0) || !std::isfinite(p.radius))
      throw std::invalid_argument(who + " has radius " + std::to_string(p.radius) +
                                  ", must be finite and > 0");
    for (int d = 0; d < D; ++d) {
      if (!std::isfinite(p.centre[d]))
        throw std::invalid_argument(who + " has a non-finite centre");
      if (domain.periodic[d] && 2.0 * p.radius >= domain.size[d])
        throw std::invalid_argument(who + " has radius " + std::to_string(p.radius) +
                                    ", must be < half the periodic length " +
                                    std::to_string(domain.size[d]) + " of axis " +
                                    std::to_string(d));
    }
  }

  // Adds the cells covered by every periodic image of particle p that overlaps the domain.
  void add_images(const Domain& domain, const Particle& particle, int p) {
    std::array<std::array<int, 3>, 3> lo{}, hi{};  // per axis and image shift -1, 0, +1
    std::array<std::array<double, 3>, 3> centre{};
    std::array<std::array<bool, 3>, 3> present{};
    for (int d = 0; d < 3; ++d) {
      for (int s = 0; s < 3; ++s) {
        present[d][s] = false;
        if (d >= D) {  // the unused z axis of 2D
          present[d][s] = s == 1;
          lo[d][s] = hi[d][s] = 0;
          centre[d][s] = 0.0;
          continue;
        }
        if (s != 1 && !domain.periodic[d]) continue;
        const double c = particle.centre[d] + (s - 1) * static_cast<double>(domain.size[d]);
        // Cells i with (i - 1/2, i + 1/2) meeting (c - r, c + r).
        const int first = std::max(0, static_cast<int>(std::floor(c - particle.radius + 0.5)));
        const int last =
            std::min(domain.size[d] - 1, static_cast<int>(std::ceil(c + particle.radius - 0.5)));
        if (first > last) continue;
        present[d][s] = true;
        lo[d][s] = first;
        hi[d][s] = last;
        centre[d][s] = c;
      }
    }
    for (int sz = 0; sz < 3; ++sz)
      for (int sy = 0; sy < 3; ++sy)
        for (int sx = 0; sx < 3; ++sx)
          if (present[0][sx] && present[1][sy] && present[2][sz])
            add_cells(domain, particle.radius, p, {centre[0][sx], centre[1][sy], centre[2][sz]},
                      {lo[0][sx], lo[1][sy], lo[2][sz]}, {hi[0][sx], hi[1][sy], hi[2][sz]});
  }

  void add_cells(const Domain& domain, double radius, int p, const std::array<double, 3>& c,
                 const std::array<int, 3>& lo, const std::array<int, 3>& hi) {
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i) {
          const std::array<double, 3> arm{i - c[0], j - c[1], D == 3 ? k - c[2] : 0.0};
          double eps;
          if constexpr (D == 2)
            eps = disc_cell_fraction({arm[0] - 0.5, arm[1] - 0.5}, radius);
          else
            eps = sphere_cell_fraction({arm[0] - 0.5, arm[1] - 0.5, arm[2] - 0.5}, radius);
          if (eps <= 0.0) continue;
          const std::int64_t key = i + static_cast<std::int64_t>(domain.size[0]) *
                                           (j + std::int64_t{domain.size[1]} * k);
          raw_.push_back({key, {i, j, k}, {p, eps, arm}});
        }
  }

  // Collects the sorted raw entries into cells with their shares; caps each total at 1 by
  // scaling the shares, so that overlapping grains keep their proportions.
  void group_cells() {
    cells_.clear();
    shares_.clear();
    shares_.reserve(raw_.size());
    for (std::size_t a = 0; a < raw_.size();) {
      std::size_t b = a;
      double total = 0.0;
      for (; b < raw_.size() && raw_[b].key == raw_[a].key; ++b) total += raw_[b].share.fraction;
      const double scale = total > 1.0 ? 1.0 / total : 1.0;
      cells_.push_back({raw_[a].cell, std::min(total, 1.0), static_cast<int>(shares_.size()),
                        static_cast<int>(b - a)});
      for (std::size_t e = a; e < b; ++e) {
        shares_.push_back(raw_[e].share);
        shares_.back().fraction *= scale;
      }
      a = b;
    }
  }

  void build_spans() {
    spans_.clear();
    for (const CoveredCell& cc : cells_) {
      const auto& x = cc.cell;
      if (!spans_.empty()) {
        RowSpan& last = spans_.back();
        if (last.j == x[1] && last.k == x[2] && last.i_end == x[0]) {
          ++last.i_end;
          continue;
        }
      }
      spans_.push_back({x[1], x[2], x[0], x[0] + 1});
    }
  }

  std::vector<Raw> raw_;
  std::vector<CoveredCell> cells_;
  std::vector<CellShare> shares_;
  std::vector<RowSpan> spans_;
};

}  // namespace lbm::imb

#endif
