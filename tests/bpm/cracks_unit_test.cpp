// Unit tests of the crack analytics of compute bpm/cracks (liggghts_fix/bpm_cracks.h) on
// synthetic crack sets whose answers are known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "bpm_cracks.h"
#include "bpm_force_law.h"

namespace bpm = bplbm::bpm;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kTension = static_cast<int>(bpm::PairState::broken_tension);
constexpr int kShear = static_cast<int>(bpm::PairState::broken_shear);

bpm::Break at(double x, double y, double z = 0.0, int mode = kTension, double width = 1.0e-3) {
  bpm::Break b{};
  b.mode = mode;
  b.x[0] = x;
  b.x[1] = y;
  b.x[2] = z;
  b.width = width;
  return b;
}

// Breaks on a line through `centre` at `degrees` to x, from -half to +half (both wings).
std::vector<bpm::Break> line(const double centre[3], double degrees, double half, int n) {
  std::vector<bpm::Break> out;
  const double c = std::cos(degrees * kPi / 180.0), s = std::sin(degrees * kPi / 180.0);
  for (int k = 0; k < n; ++k) {
    const double t = -half + 2.0 * half * k / (n - 1);
    out.push_back(at(centre[0] + t * c, centre[1] + t * s, centre[2], k % 3 ? kTension : kShear));
  }
  return out;
}

}  // namespace

TEST(BpmCracksUnit, ContactWidthIsTheSmallerDiameter) {
  EXPECT_DOUBLE_EQ(bpm::bond_contact_width(1.0e-3, 0.6e-3), 1.2e-3);
  EXPECT_DOUBLE_EQ(bpm::bond_contact_width(0.5, 0.5), 1.0);
}

TEST(BpmCracksUnit, NoBreaks) {
  const double c[3] = {1.0, 2.0, 0.0};
  const bpm::CrackSummary s = bpm::summarise_cracks({}, c, 2);
  EXPECT_EQ(s.tension + s.shear, 0);
  EXPECT_EQ(s.length, 0.0);
  EXPECT_EQ(s.extent[0], 0.0);
  EXPECT_EQ(s.angle, 0.0);
  EXPECT_EQ(s.anisotropy, 0.0);
}

// A line of breaks at a known angle gives that angle (within round-off), a line's anisotropy,
// its half length as the major extent and no minor extent; counts and length add up.
TEST(BpmCracksUnit, LineAtKnownAngle) {
  const double c[3] = {0.3, -0.2, 0.0};
  for (double degrees : {0.0, 17.0, 45.0, 60.0, 89.0, 90.0, -30.0, -75.0}) {
    const auto breaks = line(c, degrees, 0.05, 31);
    const bpm::CrackSummary s = bpm::summarise_cracks(breaks, c, 2);
    const double expected = degrees == -90.0 ? 90.0 : degrees;
    EXPECT_NEAR(s.angle, expected, 1e-9) << degrees;
    EXPECT_NEAR(s.anisotropy, 1.0, 1e-12) << degrees;
    EXPECT_NEAR(s.extent[0], 0.05, 1e-12) << degrees;
    EXPECT_NEAR(s.extent[1], 0.0, 1e-12) << degrees;
    EXPECT_EQ(s.tension, 20);
    EXPECT_EQ(s.shear, 11);
    EXPECT_NEAR(s.length, 31 * 1.0e-3, 1e-15);
    // The crack line's normal is perpendicular to it.
    const double rad = degrees * kPi / 180.0;
    EXPECT_NEAR(s.normal[0] * std::cos(rad) + s.normal[1] * std::sin(rad), 0.0, 1e-12);
  }
}

// The second moment is about the given centre, not the breaks' centroid: a one-winged crack
// from the centre has the same axis, and its extent is its full length.
TEST(BpmCracksUnit, OneWingFromTheCentre) {
  const double c[3] = {0.0, 0.0, 0.0};
  std::vector<bpm::Break> breaks;
  for (int k = 1; k <= 10; ++k) breaks.push_back(at(0.0, 0.01 * k));
  const bpm::CrackSummary s = bpm::summarise_cracks(breaks, c, 2);
  EXPECT_NEAR(s.angle, 90.0, 1e-9);
  EXPECT_NEAR(s.extent[0], 0.1, 1e-15);
  // Second moment along y: mean of (0.01 k)^2 = 1e-4 * 38.5.
  EXPECT_NEAR(s.moments[0], 38.5e-4, 1e-15);
}

// Breaks on a circle about the centre are isotropic; on an ellipse with semi-axes A > B at angle
// phi the major axis is at phi with moments A^2/2, B^2/2.
TEST(BpmCracksUnit, CircleAndEllipse) {
  const double c[3] = {1.0, 1.0, 0.0};
  const int n = 360;
  std::vector<bpm::Break> circle, ellipse;
  const double a = 0.04, b = 0.01, phi = 35.0 * kPi / 180.0;
  for (int k = 0; k < n; ++k) {
    const double t = 2.0 * kPi * k / n;
    circle.push_back(at(c[0] + a * std::cos(t), c[1] + a * std::sin(t)));
    const double u = a * std::cos(t), v = b * std::sin(t);
    ellipse.push_back(at(c[0] + u * std::cos(phi) - v * std::sin(phi),
                         c[1] + u * std::sin(phi) + v * std::cos(phi)));
  }
  const bpm::CrackSummary round = bpm::summarise_cracks(circle, c, 2);
  EXPECT_NEAR(round.anisotropy, 0.0, 1e-12);
  // Any axis of a circle is principal: the farthest of n points along it is within pi/n of it.
  EXPECT_LE(round.extent[0], a * (1.0 + 1e-15));
  EXPECT_GE(round.extent[0], a * std::cos(kPi / n));
  const bpm::CrackSummary oval = bpm::summarise_cracks(ellipse, c, 2);
  EXPECT_NEAR(oval.angle, 35.0, 1e-9);
  EXPECT_NEAR(oval.moments[0], 0.5 * a * a, 1e-15);
  EXPECT_NEAR(oval.moments[1], 0.5 * b * b, 1e-15);
  EXPECT_NEAR(oval.anisotropy, 1.0 - (b * b) / (a * a), 1e-12);
  EXPECT_NEAR(oval.extent[0], a, 1e-12);
  EXPECT_NEAR(oval.extent[1], b, 1e-12);
}

// In 3D a disc of breaks in a tilted plane gives that plane's normal as the smallest axis and a
// planarity of 1; a line gives the line's direction as the major axis.
TEST(BpmCracksUnit, PlaneNormalIn3D) {
  const double c[3] = {0.5, 0.5, 0.5};
  // The plane spanned by e1 and e2, normal n = e1 x e2.
  const double e1[3] = {1.0 / std::sqrt(2.0), 1.0 / std::sqrt(2.0), 0.0};
  const double e2[3] = {-1.0 / std::sqrt(6.0), 1.0 / std::sqrt(6.0), 2.0 / std::sqrt(6.0)};
  const double nrm[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                         e1[0] * e2[1] - e1[1] * e2[0]};
  std::vector<bpm::Break> breaks;
  for (int i = -5; i <= 5; ++i)
    for (int j = -3; j <= 3; ++j) {
      const double u = 0.01 * i, v = 0.01 * j;  // longer along e1
      breaks.push_back(at(c[0] + u * e1[0] + v * e2[0], c[1] + u * e1[1] + v * e2[1],
                          c[2] + u * e1[2] + v * e2[2]));
    }
  const bpm::CrackSummary s = bpm::summarise_cracks(breaks, c, 3);
  EXPECT_NEAR(std::fabs(s.normal[0] * nrm[0] + s.normal[1] * nrm[1] + s.normal[2] * nrm[2]), 1.0,
              1e-12);
  EXPECT_NEAR(s.planarity, 1.0, 1e-12);
  EXPECT_NEAR(std::fabs(s.axes[0][0] * e1[0] + s.axes[0][1] * e1[1] + s.axes[0][2] * e1[2]), 1.0,
              1e-12);
  EXPECT_NEAR(s.angle, 45.0, 1e-9);
  EXPECT_NEAR(s.extent[0], 0.05, 1e-12);
  EXPECT_NEAR(s.extent[1], 0.03, 1e-12);
  EXPECT_NEAR(s.extent[2], 0.0, 1e-12);
  // Variances: mean of u^2 over i = -5..5 is 1e-4 * 10, of v^2 over j = -3..3 is 1e-4 * 4.
  EXPECT_NEAR(s.moments[0], 10.0e-4, 1e-15);
  EXPECT_NEAR(s.moments[1], 4.0e-4, 1e-15);
  EXPECT_NEAR(s.anisotropy, 1.0 - 0.4, 1e-12);
}

TEST(BpmCracksUnit, SymmetricEigenMatchesTheMatrix) {
  const double m[3][3] = {{4.0, 1.0, -2.0}, {1.0, 3.0, 0.5}, {-2.0, 0.5, 1.0}};
  double values[3], vectors[3][3];
  bpm::symmetric_eigen(m, values, vectors);
  EXPECT_GE(values[0], values[1]);
  EXPECT_GE(values[1], values[2]);
  EXPECT_NEAR(values[0] + values[1] + values[2], 8.0, 1e-12);  // trace
  for (int k = 0; k < 3; ++k)
    for (int r = 0; r < 3; ++r) {
      const double mv = m[r][0] * vectors[k][0] + m[r][1] * vectors[k][1] + m[r][2] * vectors[k][2];
      EXPECT_NEAR(mv, values[k] * vectors[k][r], 1e-12);
    }
}

TEST(BpmCracksUnit, BreakdownRecordKeepsTheFirstPeak) {
  bpm::BreakdownRecord r;
  EXPECT_FALSE(r.sampled);
  r.sample(-1.0, 0.0, 0.0);  // a first sample is the peak so far, even if negative
  EXPECT_TRUE(r.sampled);
  EXPECT_EQ(r.peak, -1.0);
  r.sample(2.0, 1.0, 3.0);
  r.sample(5.0, 2.0, 7.0);
  r.sample(5.0, 3.0, 9.0);  // equal: the first is kept
  r.sample(4.0, 4.0, 20.0);
  EXPECT_EQ(r.peak, 5.0);
  EXPECT_EQ(r.time, 2.0);
  EXPECT_EQ(r.broken, 7.0);
}

// A break survives packing (gather over ranks, restart files) bit for bit; sorting orders by
// step, then atom IDs.
TEST(BpmCracksUnit, PackAndSortBreaks) {
  bpm::Break b{3, 8, kShear, 1234567, 0.125, {0.1, -0.2, 0.3}, {0.6, 0.8, 0.0}, 1.5e-3};
  std::vector<double> values;
  bpm::pack_break(b, values);
  ASSERT_EQ(values.size(), static_cast<std::size_t>(bpm::kValuesPerBreak));
  const bpm::Break back = bpm::unpack_break(values.data());
  EXPECT_EQ(back.tag_a, 3);
  EXPECT_EQ(back.tag_b, 8);
  EXPECT_EQ(back.mode, kShear);
  EXPECT_EQ(back.step, 1234567);
  EXPECT_EQ(back.time, 0.125);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(back.x[k], b.x[k]);
    EXPECT_EQ(back.normal[k], b.normal[k]);
  }
  EXPECT_EQ(back.width, 1.5e-3);

  std::vector<bpm::Break> breaks = {b, b, b};
  breaks[0].step = 9;
  breaks[1].step = 5;
  breaks[1].tag_a = 4;
  breaks[2].step = 5;
  breaks[2].tag_a = 2;
  bpm::sort_breaks(breaks);
  EXPECT_EQ(breaks[0].tag_a, 2);
  EXPECT_EQ(breaks[1].tag_a, 4);
  EXPECT_EQ(breaks[2].step, 9);
}
