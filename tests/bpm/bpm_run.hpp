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

// A 2D hexagonal packing of touching discs (diameter = spacing) as a LIGGGHTS data file (Atoms:
// id type diameter density x y z): `rows` rows, even rows with `columns` discs from (x0, y0),
// odd rows with columns - 1 shifted by half a spacing. Atom IDs follow the rows, so they are the
// same on any number of ranks. Box [0, lx] x [0, ly] x [-spacing/2, spacing/2].
inline bool write_hex_data(const std::string& path, int columns, int rows, double spacing,
                           double x0, double y0, double lx, double ly, double density) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return false;
  const int natoms = (rows + 1) / 2 * columns + rows / 2 * (columns - 1);
  std::fprintf(f, "hexagonal packing\n\n%d atoms\n1 atom types\n\n", natoms);
  std::fprintf(f, "0 %.17g xlo xhi\n0 %.17g ylo yhi\n%.17g %.17g zlo zhi\n\nAtoms\n\n", lx, ly,
               -0.5 * spacing, 0.5 * spacing);
  int id = 0;
  for (int j = 0; j < rows; ++j) {
    const bool odd = j % 2 == 1;
    for (int i = 0; i < columns - (odd ? 1 : 0); ++i) {
      const double x = x0 + (i + (odd ? 0.5 : 0.0)) * spacing;
      const double y = y0 + j * spacing * std::sqrt(3.0) / 2.0;
      std::fprintf(f, "%d 1 %.17g %.17g %.17g %.17g 0\n", ++id, spacing, density, x, y);
    }
  }
  return std::fclose(f) == 0 && id == natoms;
}

}  // namespace bpm_test

#endif
