// The 3D sample of examples/hydraulic_fracture_3d: in.prepare3d (about 3000 spheres) once, then
// its packing report, and the 3D stress boundary on the bonded sample before the cavity is carved
// (tests/hydrofrac/in.stress3d): under a triaxial stress with principal axes turned away from x,
// y, z the Love-Weber mean stress of an inner ball is the applied stress. 3000 grains, not the
// 1500 of the quickest sample: the interior mean of a packing scatters from packing to packing
// (VALIDATION.md, 3D stress boundary: up to 8% per component at 1500 grains, 3.6% at 3000).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include "bplbm_run.hpp"
#include "validation_result.hpp"

namespace {

using bplbm_test::numbers_after;
using bplbm_test::read_text;
using bplbm_test::run_bplbm;
using bplbm_test::tail;

const std::string kExample = HYDROFRAC3D_EXAMPLE;
const std::string kGrains = "3000";

// Fabric anisotropy of the bond directions n of the last file of a fix bpm/bond intact-bond
// series (line k joins points 2k and 2k + 1): |F_1 - F_3| / (tr F / 3) of F = mean n (x) n from
// the deviator's norm, sqrt(3/2) |F - tr F I / 3| (exactly |F_1 - F_3| for an axisymmetric F), -1
// if there are none. 3 / sqrt(N) on average for N independent random directions.
double fabric_anisotropy_3d(const std::string& pvd) {
  const std::string text = read_text(pvd);
  const std::size_t at = text.rfind("file=\"");
  if (at == std::string::npos) return -1.0;
  const std::size_t begin = at + 6, end = text.find('"', begin);
  const std::string vtp = pvd.substr(0, pvd.rfind('/') + 1) + text.substr(begin, end - begin);
  vtkNew<vtkXMLPolyDataReader> reader;
  if (!reader->CanReadFile(vtp.c_str())) return -1.0;
  reader->SetFileName(vtp.c_str());
  reader->Update();
  vtkPoints* points = reader->GetOutput()->GetPoints();
  if (!points || points->GetNumberOfPoints() < 2) return -1.0;
  double f[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  const vtkIdType n = points->GetNumberOfPoints() / 2;
  for (vtkIdType k = 0; k < n; ++k) {
    double a[3], b[3], d[3];
    points->GetPoint(2 * k, a);
    points->GetPoint(2 * k + 1, b);
    for (int i = 0; i < 3; ++i) d[i] = b[i] - a[i];
    const double l2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) f[i][j] += d[i] * d[j] / l2 / n;
  }
  const double mean = (f[0][0] + f[1][1] + f[2][2]) / 3.0;
  double dev2 = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double dij = f[i][j] - (i == j ? mean : 0.0);
      dev2 += dij * dij;
    }
  return std::sqrt(1.5 * dev2) / mean;
}

class Hydrofrac3d : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    setenv("OMP_NUM_THREADS", "1", 1);
    const bplbm::Stopwatch clock;
    prepared_ = run_bplbm("prepare3d", kExample + "/in.prepare3d", {{"n_grains", kGrains}});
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
  // isotropy: 3 / sqrt(N) = 0.03 for as many independent random directions as the about 9000
  // bonds of 3000 grains (the contacts of a packing scatter less)
  EXPECT_TRUE(bplbm::report_absolute("hydrofrac3d_sample_packing", "fabric_anisotropy",
                                     fabric_anisotropy_3d(prepared_.dir + "/sample3d_bonds.pvd"),
                                     0.0, 0.1, prepare_s_));
  EXPECT_GT(v[2], 0.9 * std::stod(kGrains));
  // sample_cavity radius RC sample_radius RS grains N: the cavity is r_cavity_ratio (0.2) of the
  // sample radius and takes out a few grains
  const std::vector<double> c = numbers_after(prepared_.text, "sample_cavity radius");
  ASSERT_EQ(c.size(), 3u) << tail(prepared_.text);
  EXPECT_NEAR(c[0], 0.2 * c[1], 1e-12 * c[1]);
  EXPECT_LT(c[2], v[2]);
}

// The stress boundary in 3D: S1 = -6e5 along (4, 3, 3), S2 = -3e5 along (-3, 0, 4), S3 = -2e5
// (ratios 2 and 1.5; every component of sigma non-zero), the boundary grains found once at the
// start, none of the (strong) bonds broken. The mean stress of the grains in the inner ball (0.7
// of the equivalent radius; each grain weighted by the part of its ball in it) holds each of the
// six components within 5% of the applied one, and the whole sample's (over the volume of the
// smooth boundary surface) within 0.5% (the loads' identity in static equilibrium).
TEST_F(Hydrofrac3d, StressBoundaryHoldsTheInterior) {
  ASSERT_EQ(prepared_.status, 0) << tail(prepared_.text);
  const bplbm::Stopwatch clock;
  const auto run = run_bplbm("stress3d", std::string(HYDROFRAC_TESTS) + "/in.stress3d",
                             {{"sample", solid_sample_}});
  ASSERT_EQ(run.status, 0) << tail(run.text);
  // applied xx yy zz xy xz yz measured xx yy zz xy xz yz boundary_grains N broken B
  const std::vector<double> v = numbers_after(run.text, "stress3d_confined applied");
  ASSERT_EQ(v.size(), 14u) << tail(run.text);
  const std::vector<double> whole = numbers_after(run.text, "stress3d_confined_whole measured");
  ASSERT_EQ(whole.size(), 6u) << tail(run.text);
  EXPECT_EQ(v[13], 0.0) << "bonds broke: the check is meant to be elastic";
  const char* component[6] = {"xx", "yy", "zz", "xy", "xz", "yz"};
  const bplbm::JsonLine load =
      bplbm::JsonLine().add("load", "principal -6e5 -3e5 -2e5 along (4,3,3), (-3,0,4)");
  for (int c = 0; c < 6; ++c) {
    ASSERT_NE(v[c], 0.0);
    EXPECT_TRUE(bplbm::report_relative(
        "hydrofrac3d_stress_boundary", std::string("sample_mean_stress_") + component[c], whole[c],
        v[c], 0.005, clock.seconds(),
        bplbm::JsonLine(load).add("region", "whole sample over the boundary surface")));
    EXPECT_TRUE(bplbm::report_relative(
        "hydrofrac3d_stress_boundary", std::string("interior_mean_stress_") + component[c],
        v[6 + c], v[c], 0.05, clock.seconds(),
        bplbm::JsonLine(load)
            .add("region", "ball of 0.7 of the equivalent radius, sample without cavity")
            .add("boundary_grains", v[12])));
  }
}

}  // namespace
