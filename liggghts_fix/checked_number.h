// Whole-token number reading for our styles' arguments, without LIGGGHTS: "1-e4", "1.0e-4e3",
// "nan", "inf", "1e999", "1e-320" (below the normal range), "0x1p-13" and "4294967297" (for an int)
// are refused instead of being read as something else. Each function returns an empty string on
// success, else what is wrong with the token ("is not a number", "is not finite", ...), for the
// caller's message.
#ifndef BPLBM_CHECKED_NUMBER_H
#define BPLBM_CHECKED_NUMBER_H

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

namespace bplbm {

// A finite real number spanning the whole token (strtod syntax, no trailing text).
inline std::string read_real(const char* token, double& value) {
  if (token == nullptr || *token == '\0') return "is empty";
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(token, &end);
  if (end == token || *end != '\0') return "is not a number";
  if (errno == ERANGE) return "is out of the range of a double";
  if (!std::isfinite(v)) return "is not finite";
  for (const char* c = token; *c; ++c)  // decimal only: no hexadecimal floats
    if (!std::strchr("0123456789+-.eE", *c)) return "is not a number";
  value = v;
  return "";
}

// A whole number spanning the whole token that fits in an int (checked before narrowing).
inline std::string read_int(const char* token, int& value) {
  if (token == nullptr || *token == '\0') return "is empty";
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(token, &end, 10);
  if (end == token || *end != '\0') return "is not a whole number";
  if (errno == ERANGE || v < INT_MIN || v > INT_MAX) return "does not fit in an int";
  value = static_cast<int>(v);
  return "";
}

}  // namespace bplbm

#endif
