// Runs the bplbm executable on an input script from a test and reads back what it printed.
// The test's CMakeLists passes BPLBM_BINARY, BPLBM_WORKDIR and BPLBM_MPIEXEC as definitions.
#ifndef BPLBM_TESTS_BPLBM_RUN_HPP
#define BPLBM_TESTS_BPLBM_RUN_HPP

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace bplbm_test {

using Vars = std::vector<std::pair<std::string, std::string>>;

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
  for (const auto& [key, value] : vars) cmd << " -var " << key << " " << value;
  cmd << " > screen.txt 2>&1";
  run.status = std::system(cmd.str().c_str());
  std::ifstream in(run.dir + "/screen.txt");
  std::ostringstream text;
  text << in.rdbuf();
  run.text = text.str();
  return run;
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

}  // namespace bplbm_test

#endif
