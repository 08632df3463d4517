// Runs the bplbm executable on an input script from a test and reads back what it printed; writes
// particle data files for it. The test's CMakeLists passes BPLBM_BINARY, BPLBM_WORKDIR and
// BPLBM_MPIEXEC as definitions.
#ifndef BPLBM_TESTS_BPLBM_RUN_HPP
#define BPLBM_TESTS_BPLBM_RUN_HPP

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace bplbm_test {

using Vars = std::vector<std::pair<std::string, std::string>>;

// The whole text of a file ("" if it cannot be read).
inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

struct Run {
  int status = -1;   // exit status of the run (0 = success)
  std::string dir;   // its working directory
  std::string text;  // everything it printed
};

// Runs `bplbm -in script -var k v ...` on `ranks` MPI ranks in the directory
// BPLBM_WORKDIR/name, emptied first unless `keep_directory` (to continue from its files).
inline Run run_bplbm(const std::string& name, const std::string& script, const Vars& vars = {},
                     int ranks = 1, bool keep_directory = false) {
  Run run;
  run.dir = std::string(BPLBM_WORKDIR) + "/" + name;
  std::ostringstream cmd;
  if (!keep_directory) cmd << "rm -rf '" << run.dir << "' && ";
  cmd << "mkdir -p '" << run.dir << "' && cd '" << run.dir << "' && ";
  if (ranks > 1)
    cmd << BPLBM_MPIEXEC << " --allow-run-as-root --oversubscribe -np " << ranks << " ";
  cmd << "'" << BPLBM_BINARY << "' -in '" << script << "' -log log.txt";
  for (const auto& [key, value] : vars) cmd << " -var " << key << " '" << value << "'";
  cmd << " > screen.txt 2>&1";
  run.status = std::system(cmd.str().c_str());
  run.text = read_text(run.dir + "/screen.txt");
  return run;
}

// An empty directory BPLBM_WORKDIR/name for a run's input files ("" if it cannot be made); run
// there with run_bplbm(name, ..., keep_directory = true).
inline std::string fresh_workdir(const std::string& name) {
  const std::string dir = std::string(BPLBM_WORKDIR) + "/" + name;
  const std::string cmd = "rm -rf '" + dir + "' && mkdir -p '" + dir + "'";
  return std::system(cmd.c_str()) == 0 ? dir : std::string();
}

// The numbers that follow `key` on the last line of `text` that starts with `key`
// (e.g. a `print "case u_max 1.0e-3 reference 1.0e-3"` line gives {1.0e-3, 1.0e-3}).
inline std::vector<double> numbers_after(const std::string& text, const std::string& key) {
  std::vector<double> values;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(key, 0) != 0) continue;
    values.clear();
    std::istringstream words(line.substr(key.size()));
    for (std::string w; words >> w;) {
      char* end = nullptr;
      const double v = std::strtod(w.c_str(), &end);
      if (end != w.c_str() && *end == '\0') values.push_back(v);
    }
  }
  return values;
}

// The rows of numbers of a text file; lines starting with '#' are skipped.
inline std::vector<std::vector<double>> read_table(const std::string& path) {
  std::vector<std::vector<double>> rows;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::vector<double> row;
    for (double v; words >> v;) row.push_back(v);
    if (!row.empty()) rows.push_back(row);
  }
  return rows;
}

// Largest |a - b| / max(|a|, |b|) over equal-length lists of numbers (0 where they are equal).
inline double max_relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0;
  for (std::size_t k = 0; k < a.size() && k < b.size(); ++k)
    if (a[k] != b[k])
      worst = std::max(worst, std::fabs(a[k] - b[k]) / std::max(std::fabs(a[k]), std::fabs(b[k])));
  return worst;
}

// The last lines of `text`, for failure messages.
inline std::string tail(const std::string& text, int lines = 15) {
  std::size_t pos = text.size();
  for (int n = 0; n <= lines && pos != std::string::npos && pos > 0; ++n)
    pos = text.rfind('\n', pos - 1);
  return pos == std::string::npos ? text : text.substr(pos + 1);
}

struct Particle {
  double x[3];
  double diameter, density;
  double v[3] = {0.0, 0.0, 0.0};
  double omega[3] = {0.0, 0.0, 0.0};
};

// A 2D hexagonal packing of touching discs (diameter = spacing): `rows` rows from (x0, y0), even
// rows with `columns` discs, odd rows shifted by half a spacing with columns - 1 discs, or with
// `columns` discs when `full_rows` (a packing that is periodic over columns x rows spacings).
inline std::vector<Particle> hex_packing(int columns, int rows, double spacing, double x0,
                                         double y0, bool full_rows, double density) {
  std::vector<Particle> out;
  for (int j = 0; j < rows; ++j) {
    const bool odd = j % 2 == 1;
    for (int i = 0; i < columns - (odd && !full_rows ? 1 : 0); ++i)
      out.push_back(
          {{x0 + (i + (odd ? 0.5 : 0.0)) * spacing, y0 + j * spacing * std::sqrt(3.0) / 2.0, 0.0},
           spacing,
           density});
  }
  return out;
}

// A LIGGGHTS data file (Atoms: id type diameter density x y z; Velocities: id vx vy vz wx wy
// wz). Atom IDs follow the vector, so they are the same on any number of ranks (those of
// create_atoms depend on the decomposition).
inline bool write_data(const std::string& path, const std::vector<Particle>& particles,
                       const double lo[3], const double hi[3]) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return false;
  std::fprintf(f, "bpm test particles\n\n%zu atoms\n1 atom types\n\n", particles.size());
  const char* axis[3] = {"x", "y", "z"};
  for (int d = 0; d < 3; ++d)
    std::fprintf(f, "%.17g %.17g %slo %shi\n", lo[d], hi[d], axis[d], axis[d]);
  std::fprintf(f, "\nAtoms\n\n");
  for (std::size_t k = 0; k < particles.size(); ++k) {
    const Particle& p = particles[k];
    std::fprintf(f, "%zu 1 %.17g %.17g %.17g %.17g %.17g\n", k + 1, p.diameter, p.density, p.x[0],
                 p.x[1], p.x[2]);
  }
  std::fprintf(f, "\nVelocities\n\n");
  for (std::size_t k = 0; k < particles.size(); ++k) {
    const Particle& p = particles[k];
    std::fprintf(f, "%zu %.17g %.17g %.17g %.17g %.17g %.17g\n", k + 1, p.v[0], p.v[1], p.v[2],
                 p.omega[0], p.omega[1], p.omega[2]);
  }
  return std::fclose(f) == 0;
}

}  // namespace bplbm_test

#endif
