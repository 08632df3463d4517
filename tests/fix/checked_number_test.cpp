// Whole-token number reading (liggghts_fix/checked_number.h), without LIGGGHTS.
#include "checked_number.h"

#include <gtest/gtest.h>

namespace {

TEST(CheckedNumber, ReadsWholeFiniteTokens) {
  double v = 0;
  EXPECT_EQ(bplbm::read_real("1.5e-4", v), "");
  EXPECT_DOUBLE_EQ(v, 1.5e-4);
  EXPECT_EQ(bplbm::read_real("-2", v), "");
  EXPECT_DOUBLE_EQ(v, -2.0);
  EXPECT_EQ(bplbm::read_real("0", v), "");
  EXPECT_EQ(v, 0.0);
}

TEST(CheckedNumber, RefusesWhatOthersReadAsSomethingElse) {
  for (const char* bad : {"1-e4", "1.0e-4e3", "1e-4x", "abc", "", " ", "1,5", "0x1p-13"}) {
    double v = 7;
    EXPECT_EQ(bplbm::read_real(bad, v), std::string(*bad ? "is not a number" : "is empty")) << bad;
    EXPECT_EQ(v, 7.0) << bad;  // untouched on failure
  }
  double v = 0;
  for (const char* bad : {"nan", "inf", "-inf", "NaN"})
    EXPECT_EQ(bplbm::read_real(bad, v), "is not finite") << bad;
  for (const char* bad : {"1e999", "-1e999", "1e-320"})
    EXPECT_EQ(bplbm::read_real(bad, v), "is out of the range of a double") << bad;
}

TEST(CheckedNumber, CountsAreCheckedBeforeNarrowing) {
  int n = 0;
  EXPECT_EQ(bplbm::read_int("42", n), "");
  EXPECT_EQ(n, 42);
  EXPECT_EQ(bplbm::read_int("-3", n), "");
  EXPECT_EQ(n, -3);
  for (const char* bad : {"4294967297", "-4294967297", "99999999999999999999"})
    EXPECT_EQ(bplbm::read_int(bad, n), "does not fit in an int") << bad;
  for (const char* bad : {"2.5", "1e3", "0x10", "abc", "3 "})
    EXPECT_EQ(bplbm::read_int(bad, n), "is not a whole number") << bad;
}

}  // namespace
