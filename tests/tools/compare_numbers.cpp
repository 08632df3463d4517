// compare_numbers A B [--rtol R] [--atol A] [--thermo]
//
// Compares two text files token by token: words must be equal, numbers equal within
// |a - b| <= atol + rtol * max(|a|, |b|). With --thermo both files are LIGGGHTS logs and only
// their thermo blocks (from a "Step ..." header line to "Loop time") are compared.
// Exit 0 when equal, 1 with the first difference printed, 2 on a usage or file error.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Token {
  std::string text;
  int line;
};

bool is_thermo_header(const std::string& line) {
  std::istringstream in(line);
  std::string first;
  return (in >> first) && first == "Step";
}

std::vector<Token> read_tokens(const std::string& path, bool thermo_only, bool& ok) {
  std::ifstream in(path);
  std::vector<Token> tokens;
  ok = static_cast<bool>(in);
  if (!ok) return tokens;
  std::string line;
  bool inside = !thermo_only;
  for (int n = 1; std::getline(in, line); ++n) {
    if (thermo_only) {
      if (is_thermo_header(line)) inside = true;
      if (line.rfind("Loop time", 0) == 0) inside = false;
    }
    if (!inside) continue;
    std::istringstream words(line);
    for (std::string w; words >> w;) tokens.push_back({w, n});
  }
  return tokens;
}

bool parse_number(const std::string& s, double& value) {
  char* end = nullptr;
  value = std::strtod(s.c_str(), &end);
  return end != s.c_str() && *end == '\0';
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> files;
  double rtol = 0.0, atol = 0.0;
  bool thermo = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--rtol" && i + 1 < argc) {
      rtol = std::atof(argv[++i]);
    } else if (a == "--atol" && i + 1 < argc) {
      atol = std::atof(argv[++i]);
    } else if (a == "--thermo") {
      thermo = true;
    } else {
      files.push_back(a);
    }
  }
  if (files.size() != 2) {
    std::cerr << "usage: compare_numbers A B [--rtol R] [--atol A] [--thermo]\n";
    return 2;
  }
  bool ok_a = false, ok_b = false;
  const auto a = read_tokens(files[0], thermo, ok_a);
  const auto b = read_tokens(files[1], thermo, ok_b);
  if (!ok_a || !ok_b) {
    std::cerr << "compare_numbers: cannot read " << (ok_a ? files[1] : files[0]) << "\n";
    return 2;
  }
  if (a.empty()) {
    std::cerr << "compare_numbers: " << files[0] << " has nothing to compare\n";
    return 1;
  }
  if (a.size() != b.size()) {
    std::cerr << "compare_numbers: " << a.size() << " tokens in " << files[0] << " but "
              << b.size() << " in " << files[1] << "\n";
    return 1;
  }
  double worst = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    double x, y;
    if (parse_number(a[i].text, x) && parse_number(b[i].text, y)) {
      const double diff = std::fabs(x - y);
      const double scale = std::fmax(std::fabs(x), std::fabs(y));
      if (!(diff <= atol + rtol * scale)) {
        std::cerr << "compare_numbers: line " << a[i].line << " vs " << b[i].line << ": " << x
                  << " != " << y << " (diff " << diff << ")\n";
        return 1;
      }
      if (scale > 0) worst = std::fmax(worst, diff / scale);
    } else if (a[i].text != b[i].text) {
      std::cerr << "compare_numbers: line " << a[i].line << ": '" << a[i].text << "' != '"
                << b[i].text << "'\n";
      return 1;
    }
  }
  std::printf("compare_numbers: %zu tokens equal (largest relative difference %.3g)\n", a.size(),
              worst);
  return 0;
}
