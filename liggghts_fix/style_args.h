// Keyword-by-keyword reading of a LIGGGHTS style's arguments, with the project's error messages:
//   "Illegal fix lb/imb command: tau = 0.4 must be > 0.5"
//   "Illegal fix lb/imb command: dx = 1-e4 is not a number"
//   "Illegal fix lb/imb command: collision = bkg is not one of bgk, trt"
//   "Illegal fix lb/imb command: unknown keyword 'foo' (allowed: dx, nu, ...)"
// Numbers are read whole-token (checked_number.h); choices are mapped by name, never by their
// order. Every failure ends in error->all(), so it is reported the same on every rank.
#ifndef BPLBM_STYLE_ARGS_H
#define BPLBM_STYLE_ARGS_H

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <initializer_list>
#include <string>
#include <utility>

#include "checked_number.h"
#include "error.h"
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
  // The value paired with the next argument's name among `choices`, consumed:
  //   choice("collision", {{"bgk", CollisionModel::bgk}, {"trt", CollisionModel::trt}})
  template <class V>
  V choice(const char* key, std::initializer_list<std::pair<const char*, V>> choices) {
    const char* w = word(key);
    std::string allowed;
    for (const auto& c : choices) {
      if (!std::strcmp(w, c.first)) return c.second;
      allowed += (allowed.empty() ? "" : ", ") + std::string(c.first);
    }
    fail("%s = %s is not one of %s", key, w, allowed.c_str());
  }
  bool yes_no(const char* key) { return choice<bool>(key, {{"no", false}, {"yes", true}}); }

  // A finite real number (the whole token); the message names the key and the token.
  double number(const char* key) {
    const char* w = word(key);
    double v = 0;
    const std::string problem = read_real(w, v);
    if (!problem.empty()) fail("%s = %s %s", key, w, problem.c_str());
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
  // A whole number >= bound that fits in an int (checked before narrowing).
  int integer_at_least(const char* key, int bound) {
    const char* w = word(key);
    int v = 0;
    const std::string problem = read_int(w, v);
    if (!problem.empty()) fail("%s = %s %s", key, w, problem.c_str());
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
