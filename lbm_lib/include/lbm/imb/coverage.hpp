// The covered-cell map of the immersed moving boundary: which lattice cells the particles cover,
// by how much, and for which particle. Rebuilt at each coupling step at the cost of the cells the
// particles touch: every particle (and each periodic image that reaches into the mapped window)
// is walked row by row; the cells of a row it covers whole form one run of fraction 1, found from
// the chord lengths without a per-cell test, and only the few rim cells at the run's ends get an
// exact area (2D: from the quadrant areas of their corners, each grid line's chord and angle
// computed once per particle) or the closed-form sphere volume (3D). The particles are mapped in
// parallel (threads over contiguous chunks of particles, each into its own buffers, concatenated
// in particle order), so the map is the same for any thread count.
//
// The map is a list of runs sorted by row, first cell and particle (runs()); the per-cell view
// (cells(), shares()) is built from it on first use after a mapping.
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

#ifdef _OPENMP
#include <omp.h>
#endif

#include "lbm/imb/particle.hpp"
#include "lbm/imb/solid_fraction.hpp"
#include "lbm/parallel.hpp"

namespace lbm::imb {

// The lattice the particles are mapped onto: cells per axis and which axes are periodic.
// In 2D size[2] must be 1.
struct Domain {
  std::array<int, 3> size{1, 1, 1};
  std::array<bool, 3> periodic{false, false, false};
};

// The cells [lo, hi) per axis that a mapping covers (the cells one block owns, say).
struct CellWindow {
  std::array<int, 3> lo{0, 0, 0};
  std::array<int, 3> hi{0, 0, 0};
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

// The cells begin <= i < end of row (j, k) that one periodic image of one particle covers, as
// its own fraction before any capping: 1 on [full_begin, full_end), the rim fractions
// rim_fractions()[rim + i - begin] left of it and rim_fractions()[rim + full_begin - begin + i -
// full_end] right of it, all > 0.
struct CoveredRun {
  int j, k;
  int begin, end, full_begin, full_end;
  int particle;
  int rim;
  std::array<double, 3> centre;  // of the image

  double fraction(int i, const double* rim_fractions) const {
    if (i < full_begin) return rim_fractions[rim + (i - begin)];
    if (i < full_end) return 1.0;
    return rim_fractions[rim + (full_begin - begin) + (i - full_end)];
  }
  std::array<double, 3> arm(int i) const { return {i - centre[0], j - centre[1], k - centre[2]}; }
};

template <int D>
class Coverage {
  static_assert(D == 2 || D == 3, "Coverage: D must be 2 or 3");

 public:
  // Maps the particles onto the domain (onto the cells of `window` alone where given),
  // replacing the previous map. `kept`, where given, has one entry per particle: the index in
  // the previous build's list of a particle whose runs it takes unchanged (its coverage is
  // kept, about the centre it was mapped at), or -1 to map it.
  void build(const Domain& domain, const std::vector<Particle>& particles) {
    build(domain, particles, {{0, 0, 0}, domain.size});
  }
  void build(const Domain& domain, const std::vector<Particle>& particles, const CellWindow& window,
             const int* kept = nullptr) {
    check_domain(domain);
    for (const Particle& p : particles) check_particle(domain, p);
    CellWindow clipped = window;
    for (int a = 0; a < 3; ++a) {
      clipped.lo[a] = std::max(clipped.lo[a], 0);
      clipped.hi[a] = std::min(clipped.hi[a], domain.size[a]);
    }
    if (clipped.lo != window_.lo || clipped.hi != window_.hi || domain.size != domain_.size ||
        domain.periodic != domain_.periodic)
      kept = nullptr;  // the previous runs belong to another lattice
    window_ = clipped;
    domain_ = domain;
    unsorted_.swap(previous_runs_);
    rim_.swap(previous_rim_);
    particle_runs_.swap(previous_particle_runs_);
    map_in_parallel(domain, particles, kept);
    sort_runs();
    expanded_ = false;
  }

  // The runs, sorted by row (k, then j), first cell and particle; row r of the window (r = j -
  // lo[1] + (k - lo[2]) (hi[1] - lo[1])) holds runs()[row_begin(r), row_begin(r + 1)).
  const std::vector<CoveredRun>& runs() const { return runs_; }
  const double* rim_fractions() const { return rim_.data(); }
  const CellWindow& window() const { return window_; }
  std::size_t row_begin(std::size_t row) const { return row_start_[row]; }
  std::size_t rows() const { return row_start_.empty() ? 0 : row_start_.size() - 1; }

  // The shares of cell i of the row whose runs are [first, last), in particle order, scaled so
  // that their total is at most 1 (overlapping grains keep their proportions), into
  // out[0, max_shares); returns their count, the capped total in `total`.
  int cell_shares(std::size_t first, std::size_t last, int i, CellShare* out, double& total) const {
    int count = 0;
    double sum = 0.0;
    for (std::size_t r = first; r < last && runs_[r].begin <= i; ++r) {
      const CoveredRun& run = runs_[r];
      if (i >= run.end) continue;
      const double eps = run.fraction(i, rim_.data());
      sum += eps;
      if (count == max_shares)
        throw std::runtime_error("imb::Coverage: more than " + std::to_string(max_shares) +
                                 " particles overlap cell (" + std::to_string(i) + ", " +
                                 std::to_string(run.j) + ", " + std::to_string(run.k) + ")");
      int at = count++;  // insertion by particle index
      while (at > 0 && out[at - 1].particle > run.particle) {
        out[at] = out[at - 1];
        --at;
      }
      out[at] = {run.particle, eps, run.arm(i)};
    }
    const double scale = sum > 1.0 ? 1.0 / sum : 1.0;
    if (scale != 1.0)
      for (int s = 0; s < count; ++s) out[s].fraction *= scale;
    total = std::min(sum, 1.0);
    return count;
  }

  // The per-cell view, built from the runs on first use after a mapping.
  const std::vector<CoveredCell>& cells() const {
    expand();
    return cells_;
  }
  const std::vector<CellShare>& shares() const {
    expand();
    return shares_;
  }
  bool empty() const { return runs_.empty(); }
  // Particles the last build mapped (the others kept their runs).
  int mapped_particles() const { return mapped_particles_; }

 private:
  // A thread's runs and rim fractions (rim indices local to it until concatenated).
  struct Buffer {
    std::vector<CoveredRun> runs;
    std::vector<double> rim;
    std::vector<DiscLine> x_lines, y_lines;  // 2D: the grid lines of one image's box
    int mapped = 0;                          // particles it mapped (not kept)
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

  // Threads over contiguous chunks of particles, each into its own buffer; the buffers are
  // concatenated in thread order, i.e. particle order.
  void map_in_parallel(const Domain& domain, const std::vector<Particle>& particles,
                       const int* kept) {
    const int n = static_cast<int>(particles.size());
    int threads = 1;
#ifdef _OPENMP
    if (n >= min_particles_for_threads) threads = omp_get_max_threads();
#endif
    if (static_cast<int>(buffers_.size()) < threads) buffers_.resize(threads);
    parallel_region(threads > 1, [&] {
      int t = 0, team = 1;
#ifdef _OPENMP
      t = omp_get_thread_num();
      team = omp_get_num_threads();
#endif
      Buffer& buffer = buffers_[t];
      buffer.runs.clear();
      buffer.rim.clear();
      const int first = static_cast<int>(std::int64_t(n) * t / team);
      const int last = static_cast<int>(std::int64_t(n) * (t + 1) / team);
      int mapped = 0;
      for (int p = first; p < last; ++p) {
        if (kept && kept[p] >= 0) {
          keep_runs(kept[p], p, buffer);
        } else {
          add_images(domain, particles[p], p, buffer);
          ++mapped;
        }
      }
      buffer.mapped = mapped;
      if (t == 0) team_ = team;
    });
    mapped_particles_ = 0;
    for (int t = 0; t < team_; ++t) mapped_particles_ += buffers_[t].mapped;
    unsorted_.clear();
    rim_.clear();
    for (int t = 0; t < team_; ++t) {
      const int offset = static_cast<int>(rim_.size());
      for (CoveredRun run : buffers_[t].runs) {
        run.rim += offset;
        unsorted_.push_back(run);
      }
      rim_.insert(rim_.end(), buffers_[t].rim.begin(), buffers_[t].rim.end());
    }
    particle_runs_.assign(particles.size() + 1, 0);  // the runs are in particle order
    for (const CoveredRun& run : unsorted_) ++particle_runs_[run.particle + 1];
    for (std::size_t p = 0; p < particles.size(); ++p) particle_runs_[p + 1] += particle_runs_[p];
  }

  // Copies the runs of particle q of the previous build, as particle p's.
  void keep_runs(int q, int p, Buffer& buffer) const {
    for (std::size_t r = previous_particle_runs_[q]; r < previous_particle_runs_[q + 1]; ++r) {
      CoveredRun run = previous_runs_[r];
      const int rim_cells = (run.full_begin - run.begin) + (run.end - run.full_end);
      buffer.rim.insert(buffer.rim.end(), previous_rim_.begin() + run.rim,
                        previous_rim_.begin() + run.rim + rim_cells);
      run.rim = static_cast<int>(buffer.rim.size()) - rim_cells;
      run.particle = p;
      buffer.runs.push_back(run);
    }
  }

  // Maps every periodic image of particle p that overlaps the window.
  void add_images(const Domain& domain, const Particle& particle, int p, Buffer& buffer) const {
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
        const int first =
            std::max(window_.lo[d], static_cast<int>(std::floor(c - particle.radius + 0.5)));
        const int last =
            std::min(window_.hi[d] - 1, static_cast<int>(std::ceil(c + particle.radius - 0.5)));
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
            add_runs(particle.radius, p, {centre[0][sx], centre[1][sy], centre[2][sz]},
                     {lo[0][sx], lo[1][sy], lo[2][sz]}, {hi[0][sx], hi[1][sy], hi[2][sz]}, buffer);
  }

  // Distances from the centre offset c to the nearest and farthest point of [i - 1/2, i + 1/2].
  static double near_distance(int i, double c) {
    const double lo = (i - c) - 0.5;
    return std::max({lo, -lo - 1.0, 0.0});
  }
  static double far_distance(int i, double c) {
    const double lo = (i - c) - 0.5;
    return std::max(std::fabs(lo), std::fabs(lo + 1.0));
  }

  // Adds the runs of the rows of box [lo, hi] covered by the particle image centred at c.
  // A cell is touched where its nearest point lies inside the sphere, covered whole where its
  // farthest point does (the same tests as disc_cell_overlap / sphere_cell_fraction); each
  // row's run ends and full range come from the chord lengths and are then settled by those
  // tests at the ends alone.
  void add_runs(double radius, int p, const std::array<double, 3>& c, const std::array<int, 3>& lo,
                const std::array<int, 3>& hi, Buffer& buffer) const {
    const double r2 = radius * radius;
    if constexpr (D == 2) {
      buffer.x_lines.resize(hi[0] - lo[0] + 2);
      buffer.y_lines.resize(hi[1] - lo[1] + 2);
      for (int a = 0; a <= hi[0] - lo[0] + 1; ++a)
        buffer.x_lines[a] = disc_vertical_line((lo[0] + a - c[0]) - 0.5, radius);
      for (int b = 0; b <= hi[1] - lo[1] + 1; ++b)
        buffer.y_lines[b] = disc_horizontal_line((lo[1] + b - c[1]) - 0.5, radius);
    }
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j) {
        double near2 = 0.0, far2 = 0.0;  // of the perpendicular coordinates
        {
          const double ny = near_distance(j, c[1]), fy = far_distance(j, c[1]);
          near2 = ny * ny;
          far2 = fy * fy;
          if constexpr (D == 3) {
            const double nz = near_distance(k, c[2]), fz = far_distance(k, c[2]);
            near2 += nz * nz;
            far2 += fz * fz;
          }
        }
        if (near2 >= r2) continue;
        const auto touched = [&](int i) {
          const double x = near_distance(i, c[0]);
          return x * x + near2 < r2;
        };
        const auto full = [&](int i) {
          const double x = far_distance(i, c[0]);
          return x * x + far2 <= r2;
        };
        // Touched cells [begin, end).
        const double reach = std::sqrt(r2 - near2);
        int begin = std::clamp(static_cast<int>(std::floor(c[0] - reach + 0.5)), lo[0], hi[0] + 1);
        int end = std::clamp(static_cast<int>(std::ceil(c[0] + reach - 0.5)) + 1, lo[0], hi[0] + 1);
        while (begin > lo[0] && touched(begin - 1)) --begin;
        while (begin < end && !touched(begin)) ++begin;
        while (end <= hi[0] && touched(end)) ++end;
        while (end > begin && !touched(end - 1)) --end;
        if (begin >= end) continue;
        // Whole cells [full_begin, full_end) within them.
        int full_begin = end, full_end = end;
        if (far2 < r2) {
          const double inner = std::sqrt(r2 - far2);
          full_begin = std::clamp(static_cast<int>(std::ceil(c[0] - inner + 0.5)), begin, end);
          full_end =
              std::clamp(static_cast<int>(std::floor(c[0] + inner - 0.5)) + 1, full_begin, end);
          while (full_begin > begin && full(full_begin - 1)) --full_begin;
          while (full_begin < full_end && !full(full_begin)) ++full_begin;
          while (full_end < end && full(full_end)) ++full_end;
          while (full_end > full_begin && !full(full_end - 1)) --full_end;
          if (full_begin == full_end) full_begin = full_end = end;
        }
        // The rim fractions; a rim cell at a run end whose area rounds to 0 is left out.
        const int rim = static_cast<int>(buffer.rim.size());
        const auto rim_fraction = [&](int i) {
          if constexpr (D == 2) {
            const DiscLine &x0 = buffer.x_lines[i - lo[0]], &x1 = buffer.x_lines[i - lo[0] + 1];
            const DiscLine &y0 = buffer.y_lines[j - lo[1]], &y1 = buffer.y_lines[j - lo[1] + 1];
            return std::clamp(rectangle_from_quadrants(disc_quadrant_area(x0, y0, radius),
                                                       disc_quadrant_area(x1, y0, radius),
                                                       disc_quadrant_area(x0, y1, radius),
                                                       disc_quadrant_area(x1, y1, radius)),
                              0.0, 1.0);
          } else {
            return sphere_cell_fraction({(i - c[0]) - 0.5, (j - c[1]) - 0.5, (k - c[2]) - 0.5},
                                        radius);
          }
        };
        for (int i = begin; i < full_begin; ++i) buffer.rim.push_back(rim_fraction(i));
        for (int i = full_end; i < end; ++i) buffer.rim.push_back(rim_fraction(i));
        CoveredRun run{j, k, begin, end, full_begin, full_end, p, rim, c};
        if constexpr (D == 2) run.centre[2] = 0.0;
        trim_zero_ends(run, buffer.rim);
        if (run.begin < run.end) buffer.runs.push_back(run);
      }
  }

  // Drops rim cells of fraction <= 0 (round-off at a touching corner) from the run's ends.
  static void trim_zero_ends(CoveredRun& run, const std::vector<double>& rim) {
    while (run.begin < run.full_begin && !(rim[run.rim] > 0.0)) {
      ++run.begin;
      ++run.rim;
    }
    if (run.full_begin == run.full_end) {  // no whole cells: the rim is one block
      while (run.end > run.begin && !(rim[run.rim + (run.end - 1 - run.begin)] > 0.0)) --run.end;
      run.full_begin = run.full_end = run.end;
      return;
    }
    while (run.end > run.full_end &&
           !(rim[run.rim + (run.full_begin - run.begin) + (run.end - 1 - run.full_end)] > 0.0))
      --run.end;
  }

  // Orders the runs by window row (a counting sort, stable: particle order within a row), then
  // each row by first cell.
  void sort_runs() {
    const std::size_t ny = std::max(window_.hi[1] - window_.lo[1], 0);
    const std::size_t rows = ny * std::max(window_.hi[2] - window_.lo[2], 0);
    const auto row_of = [&](const CoveredRun& run) {
      return std::size_t(run.j - window_.lo[1]) + ny * std::size_t(run.k - window_.lo[2]);
    };
    row_start_.assign(rows + 1, 0);
    for (const CoveredRun& run : unsorted_) ++row_start_[row_of(run) + 1];
    for (std::size_t row = 0; row < rows; ++row) row_start_[row + 1] += row_start_[row];
    runs_.resize(unsorted_.size());
    next_.assign(row_start_.begin(), row_start_.end() - 1);
    for (const CoveredRun& run : unsorted_) runs_[next_[row_of(run)]++] = run;
    for (std::size_t row = 0; row < rows; ++row)
      for (std::size_t a = row_start_[row] + 1; a < row_start_[row + 1]; ++a)  // insertion sort
        for (std::size_t b = a; b > row_start_[row] && runs_[b - 1].begin > runs_[b].begin; --b)
          std::swap(runs_[b - 1], runs_[b]);
  }

  // The per-cell view: the cells of each row in increasing i with their shares.
  void expand() const {
    if (expanded_) return;
    cells_.clear();
    shares_.clear();
    for (std::size_t row = 0; row + 1 < row_start_.size(); ++row) {
      const std::size_t first = row_start_[row], last = row_start_[row + 1];
      int reach = 0;  // cells before it are done
      for (std::size_t r = first; r < last; ++r) {
        for (int i = std::max(reach, runs_[r].begin); i < runs_[r].end; ++i) {
          CellShare shares[max_shares];
          double total = 0.0;
          const int count = cell_shares(r, last, i, shares, total);
          cells_.push_back(
              {{i, runs_[r].j, runs_[r].k}, total, static_cast<int>(shares_.size()), count});
          shares_.insert(shares_.end(), shares, shares + count);
        }
        reach = std::max(reach, runs_[r].end);
      }
    }
    expanded_ = true;
  }

 public:
  // At most this many particles share one cell (more would overlap each other by far more than
  // a DEM allows).
  static constexpr int max_shares = 16;

 private:
  static constexpr int min_particles_for_threads = 64;

  CellWindow window_;
  Domain domain_;
  std::vector<Buffer> buffers_;
  int team_ = 1;
  int mapped_particles_ = 0;
  std::vector<CoveredRun> unsorted_, runs_;  // in particle order; sorted by row
  std::vector<double> rim_;
  std::vector<std::size_t> particle_runs_;  // particle p's runs: unsorted_[p_r[p], p_r[p + 1])
  std::vector<CoveredRun> previous_runs_;   // unsorted_, rim_ and particle_runs_ of the last build
  std::vector<double> previous_rim_;
  std::vector<std::size_t> previous_particle_runs_;
  std::vector<std::size_t> row_start_, next_;
  mutable bool expanded_ = false;
  mutable std::vector<CoveredCell> cells_;
  mutable std::vector<CellShare> shares_;
};

}  // namespace lbm::imb

#endif
