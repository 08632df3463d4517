// Helpers for the bpm tests that run the bplbm executable on an input script of inputs/ and read
// back the numeric table it writes. BPLBM_BINARY, BPM_INPUTS, BPM_WORKDIR and BPM_MPIEXEC come
// from tests/bpm/CMakeLists.txt.
#ifndef BPLBM_TESTS_BPM_RUN_HPP
#define BPLBM_TESTS_BPM_RUN_HPP

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace bpm_test {

using Vars = std::vector<std::pair<std::string, std::string>>;
using Table = std::vector<std::vector<double>>;

// A fresh working directory for one run, below the test's build directory.
inline std::string workdir(const std::string& name) {
  const std::string dir = std::string(BPM_WORKDIR) + "/" + name;
  const std::string cmd = "rm -rf '" + dir + "' && mkdir -p '" + dir + "'";
  return std::system(cmd.c_str()) == 0 ? dir : std::string();
}

// Runs `bplbm -in inputs/<script> -var k v ...` in `dir` on `ranks` MPI ranks; output in log.txt.
// Returns the exit status (0 on success).
inline int run_bplbm(const std::string& dir, const std::string& script, const Vars& vars,
                     int ranks = 1) {
  std::ostringstream cmd;
  cmd << "cd '" << dir << "' && ";
  if (ranks > 1) cmd << BPM_MPIEXEC << " --allow-run-as-root --oversubscribe -np " << ranks << " ";
  cmd << "'" << BPLBM_BINARY << "' -in '" << BPM_INPUTS << "/" << script << "'";
  for (const auto& [key, value] : vars) cmd << " -var " << key << " " << value;
  cmd << " > log.txt 2>&1";
  return std::system(cmd.str().c_str());
}

// The rows of numbers of a text file; lines starting with '#' or holding a word are skipped.
inline Table read_table(const std::string& path) {
  Table rows;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::vector<double> row;
    std::string w;
    bool numeric = true;
    while (words >> w) {
      char* end = nullptr;
      const double value = std::strtod(w.c_str(), &end);
      if (end == w.c_str() || *end != '\0') {
        numeric = false;
        break;
      }
      row.push_back(value);
    }
    if (numeric && !row.empty()) rows.push_back(row);
  }
  return rows;
}

// The whole text of a file ("" if it cannot be read).
inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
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

}  // namespace bpm_test

#endif
