// A validation result: one number against its reference, with the case's tolerance.
//
//   EXPECT_TRUE(bplbm::report_relative("poiseuille_trt_exact", "u_max", u, u_exact, 1e-12, t));
//
// prints {"case":"poiseuille_trt_exact","quantity":"u_max","value":..,"reference":..,
//         "rel_error":..,"tolerance":1e-12,"pass":true,"wall_s":..}
// `pass` is exactly the comparison the test asserts, so validation.jsonl and the test agree.
#ifndef BPLBM_VALIDATION_RESULT_HPP
#define BPLBM_VALIDATION_RESULT_HPP

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <string>

#include "json_line.hpp"

namespace bplbm {

// Reports `error` (computed by the caller, named by `error_key`) against `tolerance`.
inline bool report_error(const std::string& case_key, const std::string& quantity, double value,
                         double reference, const std::string& error_key, double error,
                         double tolerance, double wall_s, const JsonLine& extra = {}) {
  const bool pass = error <= tolerance;  // false for NaN
  JsonLine line;
  line.add("case", case_key)
      .add("quantity", quantity)
      .add("value", value)
      .add("reference", reference)
      .add(error_key, error)
      .add("tolerance", tolerance)
      .add("pass", pass)
      .add("wall_s", wall_s)
      .merge(extra);
  // The CTest test that produced the line (set by bplbm_add_gtest), to rerun it by name.
  if (const char* test = std::getenv("BPLBM_TEST")) line.add("test", test);
  line.emit();
  return pass;
}

// |value - reference| / |reference| <= tolerance
inline bool report_relative(const std::string& case_key, const std::string& quantity,
                            double value, double reference, double tolerance, double wall_s,
                            const JsonLine& extra = {}) {
  const double error = std::fabs(value - reference) / std::fabs(reference);
  return report_error(case_key, quantity, value, reference, "rel_error", error, tolerance, wall_s,
                      extra);
}

// |value - reference| <= tolerance (for quantities whose reference is 0 or an order of accuracy)
inline bool report_absolute(const std::string& case_key, const std::string& quantity,
                            double value, double reference, double tolerance, double wall_s,
                            const JsonLine& extra = {}) {
  return report_error(case_key, quantity, value, reference, "abs_error",
                      std::fabs(value - reference), tolerance, wall_s, extra);
}

// Wall-clock stopwatch for the wall_s field.
class Stopwatch {
 public:
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace bplbm

#endif
