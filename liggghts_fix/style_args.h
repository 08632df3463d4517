// Keyword-by-keyword reading of a LIGGGHTS style's arguments, with the project's error messages:
//   "Illegal fix lb/imb command: tau = 0.4 must be > 0.5"
//   "Illegal fix lb/imb command: unknown keyword 'foo' (allowed: dx, nu, ...)"
// Every failure ends in error->all(), so it is reported the same on every rank.
#ifndef BPLBM_STYLE_ARGS_H
#define BPLBM_STYLE_ARGS_H

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "error.h"
#include "force.h"
#include "lammps.h"

namespace bplbm {

class StyleArgs {
 public:
  // `command` names the style in messages ("fix lb/imb"); arguments are read from arg[first].
  StyleArgs(LAMMPS_NS::LAMMPS* lmp, const char* command, int narg, char** arg, int first)
      : lmp_(lmp), command_(command), narg_(narg), arg_(arg), i_(first) {}

  bool done() const { return i_ >= narg_; }
  // The next argument, consumed. `what` names it in the message when it is missing.
  const char* word(const char* what) {
    if (done()) fail("%s needs a value", what);
    return arg_[i_++];
  }
  // Consumes the next argument if it equals `w`.
  bool accept(const char* w) {
    if (done() || std::strcmp(arg_[i_], w) != 0) return false;
    ++i_;
    return true;
  }
  // Returns the index of the next argument among `choices` ("bgk|trt"), consumed.
  int choice(const char* key, const char* choices) {
    const char* w = word(key);
    int index = 0;
    for (const char* c = choices; *c; ++index) {
      const char* bar = std::strchr(c, '|');
      const size_t n = bar ? size_t(bar - c) : std::strlen(c);
      if (std::strlen(w) == n && std::strncmp(w, c, n) == 0) return index;
      c += n + (bar ? 1 : 0);
    }
    fail("%s = %s is not one of %s", key, w, choices);
  }

  // A real number with a range check; the message names the key, the value and the range.
  double number(const char* key) {
    const char* w = word(key);
    const double v = lmp_->force->numeric(FLERR, w);
    if (!std::isfinite(v)) fail("%s = %s must be a finite number", key, w);
    last_ = w;
    return v;
  }
  double greater(const char* key, double bound) {
    const double v = number(key);
    if (!(v > bound)) fail("%s = %s must be > %g", key, last_, bound);
    return v;
  }
  double at_least(const char* key, double bound) {
    const double v = number(key);
    if (!(v >= bound)) fail("%s = %s must be >= %g", key, last_, bound);
    return v;
  }
  double in_range(const char* key, double lo, double hi) {
    const double v = number(key);
    if (!(v >= lo && v <= hi)) fail("%s = %s must be in [%g, %g]", key, last_, lo, hi);
    return v;
  }
  int integer_at_least(const char* key, int bound) {
    const char* w = word(key);
    const int v = lmp_->force->inumeric(FLERR, w);
    if (v < bound) fail("%s = %s must be an integer >= %d", key, w, bound);
    return v;
  }

  [[noreturn]] void fail(const char* format, ...) const {
    char detail[512];
    va_list args;
    va_start(args, format);
    std::vsnprintf(detail, sizeof detail, format, args);
    va_end(args);
    const std::string message = "Illegal " + command_ + " command: " + detail;
    lmp_->error->all(FLERR, message.c_str());
    std::abort();  // error->all does not return
  }

 private:
  LAMMPS_NS::LAMMPS* lmp_;
  std::string command_;
  int narg_;
  char** arg_;
  int i_;
  const char* last_ = "";
};

}  // namespace bplbm

#endif
