// Unit tests of fix bpm/bond's ParaView output (liggghts_fix/bpm_vtk.h) without LIGGGHTS: the
// crack and bond PolyData read back with VTK's reader, and the .pvd time series.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "bpm_force_law.h"
#include "bpm_vtk.h"
#include "crack_file.hpp"

#include <vtkPointData.h>

namespace bpm = bplbm::bpm;

namespace {

std::string temp_dir(const std::string& name) {
  const std::string dir = std::string(::testing::TempDir()) + "bpm_vtk_" + name;
  EXPECT_EQ(std::system(("rm -rf '" + dir + "' && mkdir -p '" + dir + "'").c_str()), 0);
  return dir;
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

// Each break is a segment of its contact width, centred on the contact point, perpendicular to
// the contact normal, with its mode, step, time and atom IDs.
TEST(BpmVtkUnit, CracksAreSegmentsAcrossTheContact) {
  const int tension = static_cast<int>(bpm::PairState::broken_tension);
  const int shear = static_cast<int>(bpm::PairState::broken_shear);
  const double s = std::sqrt(0.5);
  const std::vector<bpm::Break> breaks = {
      {1, 2, tension, 10, 0.5, {1.0, 2.0, 0.0}, {1.0, 0.0, 0.0}, 0.2},
      {3, 7, shear, 20, 1.5, {-1.0, 0.5, 0.0}, {s, s, 0.0}, 0.1}};
  const std::string dir = temp_dir("cracks");
  bpm::PvdSeries series(dir + "/cracks.vtp");
  const std::string path = series.write(20, 1.5, bpm::crack_polydata(breaks, 2));
  EXPECT_EQ(path, dir + "/cracks_20.vtp");
  // VTK's binary, compressed format.
  const std::string bytes = read_all(path);
  EXPECT_NE(bytes.find("vtkZLibDataCompressor"), std::string::npos);
  EXPECT_NE(bytes.find("format=\"appended\""), std::string::npos);

  const auto back = bplbm_test::read_crack_file(path);
  ASSERT_EQ(back.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const bpm::Break& b = breaks[k];
    EXPECT_EQ(back[k].id_a, b.tag_a);
    EXPECT_EQ(back[k].id_b, b.tag_b);
    EXPECT_EQ(back[k].mode, b.mode);
    EXPECT_EQ(back[k].step, b.step);
    EXPECT_EQ(back[k].time, b.time);
    EXPECT_EQ(back[k].width, b.width);
    double length2 = 0.0, along_normal = 0.0;
    for (int d = 0; d < 3; ++d) {
      EXPECT_NEAR(back[k].x[d], b.x[d], 1e-15);
      const double e = back[k].end[1][d] - back[k].end[0][d];
      length2 += e * e;
      along_normal += e * b.normal[d];
    }
    EXPECT_NEAR(std::sqrt(length2), b.width, 1e-15);
    EXPECT_NEAR(along_normal, 0.0, 1e-15);
  }
}

// In 3D the segment lies in the contact plane, also for a normal along z; the normal is stored.
TEST(BpmVtkUnit, CrackSegmentsIn3D) {
  const std::vector<bpm::Break> breaks = {{1, 2, 2, 1, 0.0, {0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, 0.4},
                                          {1, 3, 2, 1, 0.0, {0.0, 0.0, 0.0}, {0.0, 0.6, 0.8}, 0.4}};
  const std::string dir = temp_dir("cracks3d");
  bpm::PvdSeries series(dir + "/c");
  const auto back =
      bplbm_test::read_crack_file(series.write(1, 0.0, bpm::crack_polydata(breaks, 3)));
  ASSERT_EQ(back.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    double length2 = 0.0, along_normal = 0.0;
    for (int d = 0; d < 3; ++d) {
      const double e = back[k].end[1][d] - back[k].end[0][d];
      length2 += e * e;
      along_normal += e * breaks[k].normal[d];
    }
    EXPECT_NEAR(std::sqrt(length2), 0.4, 1e-15);
    EXPECT_NEAR(along_normal, 0.0, 1e-15);
    for (int d = 0; d < 3; ++d) EXPECT_EQ(back[k].normal[d], breaks[k].normal[d]);
  }
}

TEST(BpmVtkUnit, BondsAreLinesBetweenCentres) {
  const std::vector<bpm::BondLine> bonds = {{1, 2, {0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}},
                                            {2, 5, {1.0, 0.0, 0.0}, {1.5, 0.8, 0.0}}};
  const std::string dir = temp_dir("bonds");
  bpm::PvdSeries series(dir + "/bonds.pvd");
  const std::string path = series.write(3, 0.25, bpm::bond_polydata(bonds));
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* data = reader->GetOutput();
  ASSERT_EQ(data->GetNumberOfCells(), 2);
  ASSERT_EQ(data->GetNumberOfPoints(), 4);
  vtkDataArray* id_b = data->GetCellData()->GetArray("id_b");
  ASSERT_NE(id_b, nullptr);
  EXPECT_EQ(id_b->GetTuple1(1), 5.0);
  double p[3];
  data->GetPoint(3, p);
  EXPECT_EQ(p[0], 1.5);
  EXPECT_EQ(p[1], 0.8);
}

TEST(BpmVtkUnit, GrainsAreVerticesWithTheirData) {
  const std::vector<bpm::Grain> grains = {{4, 1, {0.1, 0.2, 0.0}, {1.0, -2.0, 0.0}, 5e-4, 6},
                                          {9, 2, {0.3, 0.2, 0.0}, {0.0, 0.5, 0.0}, 7e-4, 0}};
  const std::string dir = temp_dir("grains");
  bpm::PvdSeries series(dir + "/grains.pvd");
  const std::string path = series.write(7, 0.5, bpm::grain_polydata(grains));
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* data = reader->GetOutput();
  ASSERT_EQ(data->GetNumberOfPoints(), 2);
  EXPECT_EQ(data->GetNumberOfVerts(), 2);
  vtkPointData* pd = data->GetPointData();
  for (const char* name : {"id", "type", "radius", "velocity", "intact_bonds"})
    ASSERT_NE(pd->GetArray(name), nullptr) << name;
  EXPECT_EQ(pd->GetArray("id")->GetTuple1(1), 9.0);
  EXPECT_EQ(pd->GetArray("type")->GetTuple1(1), 2.0);
  EXPECT_EQ(pd->GetArray("radius")->GetTuple1(0), 5e-4);
  EXPECT_EQ(pd->GetArray("intact_bonds")->GetTuple1(0), 6.0);
  EXPECT_EQ(pd->GetArray("velocity")->GetComponent(0, 1), -2.0);
  double p[3];
  data->GetPoint(1, p);
  EXPECT_EQ(p[0], 0.3);
}

// The .pvd lists the steps written, in order; a step written again (end of run) or an earlier
// step (a continued run) drops the entries from that step on. No temporary file is left.
TEST(BpmVtkUnit, PvdSeries) {
  const std::string dir = temp_dir("series");
  bpm::PvdSeries series(dir + "/cracks.vtp");
  EXPECT_EQ(series.pvd_path(), dir + "/cracks.pvd");
  const std::string empty = bpm::crack_polydata({}, 2);
  series.write(100, 0.1, empty);
  series.write(200, 0.2, empty);
  series.write(200, 0.2, empty);
  std::string pvd = read_all(series.pvd_path());
  EXPECT_NE(pvd.find("type=\"Collection\""), std::string::npos);
  EXPECT_NE(pvd.find("file=\"cracks_100.vtp\""), std::string::npos);
  EXPECT_EQ(pvd.find("cracks_200.vtp"), pvd.rfind("cracks_200.vtp"));  // listed once
  EXPECT_LT(pvd.find("cracks_100.vtp"), pvd.find("cracks_200.vtp"));
  EXPECT_NE(pvd.find("timestep=\"0.20000000000000001\""), std::string::npos);
  series.write(150, 0.15, empty);
  pvd = read_all(series.pvd_path());
  EXPECT_EQ(pvd.find("cracks_200.vtp"), std::string::npos);
  EXPECT_NE(pvd.find("cracks_150.vtp"), std::string::npos);
  EXPECT_FALSE(std::ifstream(series.pvd_path() + ".tmp").good());
  EXPECT_TRUE(bplbm_test::read_crack_file(dir + "/cracks_150.vtp").empty());
}

TEST(BpmVtkUnit, UnwritableDirectoryThrowsNamingTheFile) {
  bpm::PvdSeries series("/nonexistent_dir_for_bpm_vtk/cracks.vtp");
  try {
    series.write(1, 0.0, bpm::crack_polydata({}, 2));
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir_for_bpm_vtk/cracks_1.vtp"),
              std::string::npos)
        << e.what();
  }
}
