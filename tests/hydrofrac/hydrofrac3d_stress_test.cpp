// The 3D sample of examples/hydraulic_fracture_3d: in.prepare3d (quick: about 1500 spheres) once,
// then its packing report, and the 3D stress boundary on the bonded sample before the cavity is
// carved (tests/hydrofrac/in.stress3d): under a triaxial stress with principal axes turned away
// from x, y, z the Love-Weber mean stress of an inner ball is the applied stress.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "bplbm_run.hpp"
#include "validation_result.hpp"

namespace {

using bplbm_test::numbers_after;
using bplbm_test::run_bplbm;
using bplbm_test::tail;

const std::string kExample = HYDROFRAC3D_EXAMPLE;
const std::string kQuickGrains = "1500";

class Hydrofrac3d : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    setenv("OMP_NUM_THREADS", "1", 1);
    const bplbm::Stopwatch clock;
    prepared_ = run_bplbm("prepare3d", kExample + "/in.prepare3d", {{"n_grains", kQuickGrains}});
    prepare_s_ = clock.seconds();
    solid_sample_ = prepared_.dir + "/sample3d_solid.restart";
  }

  static bplbm_test::Run prepared_;
  static std::string solid_sample_;
  static double prepare_s_;
};

bplbm_test::Run Hydrofrac3d::prepared_;
std::string Hydrofrac3d::solid_sample_;
double Hydrofrac3d::prepare_s_ = 0.0;

// sample_packing volume_fraction PHI contact_number Z grains N bonds B locked_in_ratio L, and the
// cavity line: a frictionless random packing of spheres jams at a volume fraction of about 0.64
// (O'Hern et al. 2003; the polydispersity and the overlaps under load add up to a few hundredths)
// with an isostatic mean contact number of 6 (the bonds also join pairs within the bonding
// tolerance); the locked-in stress is below 5% of the confinement.
TEST_F(Hydrofrac3d, SamplePackingIsDenseAndUnloaded) {
  ASSERT_EQ(prepared_.status, 0) << tail(prepared_.text);
  const std::vector<double> v = numbers_after(prepared_.text, "sample_packing volume_fraction");
  ASSERT_EQ(v.size(), 5u) << tail(prepared_.text);
  EXPECT_TRUE(bplbm::report_absolute("hydrofrac3d_sample_packing", "volume_fraction", v[0], 0.64,
                                     0.03, prepare_s_,
                                     bplbm::JsonLine().add("grains", v[2]).add("bonds", v[3])));
  EXPECT_TRUE(bplbm::report_absolute("hydrofrac3d_sample_packing", "contact_number", v[1], 6.0,
                                     0.75, prepare_s_));
  EXPECT_TRUE(bplbm::report_absolute("hydrofrac3d_sample_packing", "locked_in_ratio", v[4], 0.0,
                                     0.05, prepare_s_));
  EXPECT_GT(v[2], 0.9 * std::stod(kQuickGrains));
  // sample_cavity radius RC sample_radius RS grains N: the cavity is r_cavity_ratio (0.2) of the
  // sample radius and takes out a few grains
  const std::vector<double> c = numbers_after(prepared_.text, "sample_cavity radius");
  ASSERT_EQ(c.size(), 5u) << tail(prepared_.text);
  EXPECT_NEAR(c[0], 0.2 * c[2], 1e-12 * c[2]);
  EXPECT_LT(c[4], v[2]);
}

// The stress boundary in 3D: S1 = -6e5 along (4, 3, 3), S2 = -3e5 along (-3, 0, 4), S3 = -2e5
// (ratios 2 and 1.5; every component of sigma non-zero); the mean stress of the grains in the
// inner ball (radius 0.7 of the equivalent radius of the boundary surface) holds each of the six
// components within 5% of it; none of the (strong) bonds breaks.
TEST_F(Hydrofrac3d, StressBoundaryHoldsTheInterior) {
  ASSERT_EQ(prepared_.status, 0) << tail(prepared_.text);
  const bplbm::Stopwatch clock;
  const auto run = run_bplbm("stress3d", std::string(HYDROFRAC_TESTS) + "/in.stress3d",
                             {{"sample", solid_sample_}});
  ASSERT_EQ(run.status, 0) << tail(run.text);
  // applied xx yy zz xy xz yz measured xx yy zz xy xz yz boundary_grains N broken B
  const std::vector<double> v = numbers_after(run.text, "stress3d_confined applied");
  ASSERT_EQ(v.size(), 16u) << tail(run.text);
  const char* component[6] = {"xx", "yy", "zz", "xy", "xz", "yz"};
  for (int c = 0; c < 6; ++c) {
    ASSERT_NE(v[c], 0.0);
    EXPECT_TRUE(bplbm::report_error(
        "hydrofrac3d_stress_boundary", std::string("interior_mean_stress_") + component[c],
        v[7 + c], v[c], "rel_error", std::fabs(v[7 + c] - v[c]) / std::fabs(v[c]), 0.05,
        clock.seconds(),
        bplbm::JsonLine()
            .add("load", "principal -6e5 -3e5 -2e5 along (4,3,3), (-3,0,4)")
            .add("region", "ball of 0.7 of the equivalent radius, sample without cavity")
            .add("boundary_grains", v[13])));
  }
  EXPECT_EQ(v[15], 0.0) << "bonds broke: the check is meant to be elastic";
  // the whole sample over the volume of the boundary surface: the loads' identity (exact for the
  // loads; the grains' motion and those outside the surface are left), reported
  const std::vector<double> whole = numbers_after(run.text, "stress3d_confined_whole measured");
  ASSERT_EQ(whole.size(), 6u) << tail(run.text);
  for (int c = 0; c < 6; ++c)
    bplbm::JsonLine()
        .add("case", "hydrofrac3d_stress_boundary")
        .add("quantity", std::string("sample_mean_stress_") + component[c])
        .add("value", whole[c])
        .add("reference", v[c])
        .add("rel_error", std::fabs(whole[c] - v[c]) / std::fabs(v[c]))
        .add("wall_s", clock.seconds())
        .add("source", "whole sample over the volume of the boundary surface, reported")
        .emit();
}

}  // namespace
