// VtkSeriesWriter: files read back with VTK's own XML readers match the fields in memory.
// Runs on 1 process and under mpirun (2, 4 ranks with uneven cuts).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLPImageDataReader.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "../mpi/flow_cases.hpp"
#include "../mpi/test_cuts.hpp"
#include "lbm/io/vtk_writer.hpp"
#include "validation_result.hpp"

namespace {

using lbm::Box;
using lbm::io::FieldView;
using lbm::io::VtkGeometry;
using lbm::io::VtkLayout;
using lbm::io::VtkSeriesWriter;
using lbm::mpi::Communicator;
using lbm::mpi::Decomposition;

// A fresh directory for this test, shared by all ranks.
std::string test_directory(const Communicator& comm, const std::string& name) {
  const std::string dir = "vtk_test_" + name + "_np" + std::to_string(comm.size());
  if (comm.rank() == 0) {
    std::system(("rm -rf '" + dir + "'").c_str());
    ::mkdir(dir.c_str(), 0755);
  }
  comm.barrier();
  return dir;
}

// Distinct, position-coded values of component c at global cell (x, y, z) and step s; sums of
// powers of two, exact in double whatever the compiler contracts.
double value(int c, int x, int y, int z, long s) {
  return 1.0 + x / 64.0 + 2.0 * y + 64.0 * z + 4096.0 * c + 0.5 * s;
}

// The fields of one rank's box, stored with ghost padding (pad cells around the box) so the
// writer must honour the strides.
struct BlockFields {
  static constexpr int pad = 2;
  Box box;
  int sx, sy, sz;
  std::vector<double> rho, ux, uy, uz, solid;

  BlockFields(const Box& b, bool two_d, long step) : box(b) {
    sx = lbm::mpi::extent(b, 0) + 2 * pad, sy = lbm::mpi::extent(b, 1) + 2 * pad,
    sz = lbm::mpi::extent(b, 2) + (two_d ? 0 : 2 * pad);
    const std::size_t n = std::size_t(sx) * sy * sz;
    for (auto* v : {&rho, &ux, &uy, &uz, &solid}) v->assign(n, -1.0);
    for (int k = 0; k < lbm::mpi::extent(b, 2); ++k)
      for (int j = 0; j < lbm::mpi::extent(b, 1); ++j)
        for (int i = 0; i < lbm::mpi::extent(b, 0); ++i) {
          const std::size_t at = first() + i + std::size_t(sx) * (j + std::size_t(sy) * k);
          const int x = b.lo[0] + i, y = b.lo[1] + j, z = b.lo[2] + k;
          rho[at] = value(0, x, y, z, step);
          ux[at] = value(1, x, y, z, step);
          uy[at] = value(2, x, y, z, step);
          uz[at] = value(3, x, y, z, step);
          solid[at] = (x + y + z) % 3 == 0 ? 1.0 : 0.0;
        }
  }
  std::size_t first() const {
    const int pz = sz == lbm::mpi::extent(box, 2) ? 0 : pad;
    return pad + std::size_t(sx) * (pad + std::size_t(sy) * pz);
  }
  std::vector<FieldView> views(bool two_d) const {
    auto strided = [&](FieldView f) {
      f.stride_y = sx;
      f.stride_z = std::int64_t(sx) * sy;
      return f;
    };
    std::vector<const double*> u = {&ux[first()], &uy[first()]};
    if (!two_d) u.push_back(&uz[first()]);
    return {strided(lbm::io::scalar_field("rho", &rho[first()])),
            strided(lbm::io::vector_field("velocity", u)),
            strided(lbm::io::scalar_field("solid_fraction", &solid[first()]))};
  }
};

// Largest deviation of a read-back image from the expected fields of the whole lattice.
double max_deviation(vtkImageData* image, const std::array<int, 3>& n, bool two_d, long step) {
  vtkDataArray* rho = image->GetCellData()->GetArray("rho");
  vtkDataArray* u = image->GetCellData()->GetArray("velocity");
  vtkDataArray* solid = image->GetCellData()->GetArray("solid_fraction");
  if (!rho || !u || !solid || u->GetNumberOfComponents() != 3 ||
      rho->GetNumberOfTuples() != std::int64_t(n[0]) * n[1] * n[2])
    return HUGE_VAL;
  double deviation = 0;
  vtkIdType id = 0;
  for (int z = 0; z < n[2]; ++z)
    for (int y = 0; y < n[1]; ++y)
      for (int x = 0; x < n[0]; ++x, ++id) {
        deviation =
            std::max(deviation, std::fabs(rho->GetComponent(id, 0) - value(0, x, y, z, step)));
        for (int c = 0; c < 3; ++c) {
          const double expected = (c == 2 && two_d) ? 0.0 : value(1 + c, x, y, z, step);
          deviation = std::max(deviation, std::fabs(u->GetComponent(id, c) - expected));
        }
        const double s = (x + y + z) % 3 == 0 ? 1.0 : 0.0;
        deviation = std::max(deviation, std::fabs(solid->GetComponent(id, 0) - s));
      }
  return deviation;
}

void expect_geometry(vtkImageData* image, const std::array<int, 3>& n, bool two_d,
                     const VtkGeometry& g) {
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], n[0] + 1);
  EXPECT_EQ(dims[1], n[1] + 1);
  EXPECT_EQ(dims[2], two_d ? 1 : n[2] + 1);
  double spacing[3], origin[3];
  image->GetSpacing(spacing);
  image->GetOrigin(origin);
  for (int a = 0; a < 3; ++a) {
    EXPECT_DOUBLE_EQ(spacing[a], g.spacing);
    const double half = (a == 2 && two_d) ? 0.0 : 0.5 * g.spacing;
    EXPECT_DOUBLE_EQ(origin[a], g.origin[a] - half) << "axis " << a;
  }
}

// The (timestep, file) entries of a .pvd.
std::vector<std::pair<double, std::string>> pvd_entries(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const std::regex dataset("<DataSet timestep=\"([^\"]+)\"[^>]*file=\"([^\"]+)\"");
  std::vector<std::pair<double, std::string>> entries;
  for (auto it = std::sregex_iterator(s.begin(), s.end(), dataset); it != std::sregex_iterator();
       ++it)
    entries.emplace_back(std::stod((*it)[1].str()), (*it)[2].str());
  return entries;
}

struct Case {
  std::array<int, 3> size;
  VtkLayout layout;
  const char* label;
};

class VtkReadback : public ::testing::TestWithParam<Case> {};

TEST_P(VtkReadback, FilesMatchFieldsAndPvdListsEveryStep) {
  const bplbm::Stopwatch clock;
  const Case c = GetParam();
  const Communicator comm;
  const bool two_d = c.size[2] == 1;
  const Decomposition decomposition =
      bplbm::uneven_decomposition(c.size, comm.size(), {true, false, true});
  const std::string dir = test_directory(comm, c.label);
  const VtkGeometry geometry{{0.25, -1.5, 3.0}, 0.125};
  VtkSeriesWriter writer(comm, dir, "flow", decomposition, geometry, c.layout);
  const std::vector<long> steps = {0, 10, 20};
  for (long step : steps) {
    const BlockFields fields(decomposition.box(comm.rank()), two_d, step);
    writer.write(step, 0.5 * step, fields.views(two_d));
  }
  if (comm.rank() != 0) return;

  const auto entries = pvd_entries(writer.pvd_path());
  ASSERT_EQ(entries.size(), steps.size());
  double deviation = 0;
  for (std::size_t s = 0; s < steps.size(); ++s) {
    EXPECT_DOUBLE_EQ(entries[s].first, 0.5 * steps[s]);
    const std::string file = dir + "/" + entries[s].second;
    vtkImageData* image = nullptr;
    vtkNew<vtkXMLPImageDataReader> pieces;
    vtkNew<vtkXMLImageDataReader> single;
    if (c.layout == VtkLayout::pieces) {
      ASSERT_TRUE(pieces->CanReadFile(file.c_str())) << file;
      pieces->SetFileName(file.c_str());
      pieces->Update();
      image = pieces->GetOutput();
      EXPECT_EQ(pieces->GetNumberOfPieces(), comm.size());
    } else {
      ASSERT_TRUE(single->CanReadFile(file.c_str())) << file;
      single->SetFileName(file.c_str());
      single->Update();
      image = single->GetOutput();
    }
    expect_geometry(image, c.size, two_d, geometry);
    deviation = std::max(deviation, max_deviation(image, c.size, two_d, steps[s]));
  }
  // Binary doubles round-trip exactly.
  EXPECT_TRUE(bplbm::report_absolute("vtk_readback", std::string("max_abs_deviation_") + c.label,
                                     deviation, 0.0, 0.0, clock.seconds(),
                                     bplbm::JsonLine()
                                         .add("source", "VTK XML readers (vtkXMLPImageDataReader)")
                                         .add("ranks", comm.size())));
}

INSTANTIATE_TEST_SUITE_P(Layouts, VtkReadback,
                         ::testing::Values(Case{{23, 17, 1}, VtkLayout::pieces, "pieces_2d"},
                                           Case{{13, 9, 7}, VtkLayout::pieces, "pieces_3d"},
                                           Case{{13, 9, 7}, VtkLayout::single_file, "single_3d"}),
                         [](const auto& info) { return std::string(info.param.label); });

TEST(VtkSeries, RestartDropsStepsFromTheAbandonedRun) {
  const Communicator comm;
  const std::array<int, 3> size{11, 8, 1};
  const Decomposition decomposition = bplbm::uneven_decomposition(size, comm.size(), {});
  const std::string dir = test_directory(comm, "restart");
  const BlockFields fields(decomposition.box(comm.rank()), true, 0);
  {
    VtkSeriesWriter first(comm, dir, "run", decomposition);
    for (long step : {0, 10, 20, 30}) first.write(step, double(step), fields.views(true));
  }
  VtkSeriesWriter restarted(comm, dir, "run", decomposition);
  restarted.write(20, 20.0, fields.views(true));
  restarted.write(40, 40.0, fields.views(true));
  if (comm.rank() != 0) return;
  const auto entries = pvd_entries(restarted.pvd_path());
  ASSERT_EQ(entries.size(), 4u);
  EXPECT_EQ(entries[0].second, "run_000000.pvti");
  EXPECT_EQ(entries[1].second, "run_000010.pvti");
  EXPECT_EQ(entries[2].second, "run_000020.pvti");
  EXPECT_EQ(entries[3].second, "run_000040.pvti");
}

// The output fields of a distributed solver, read back, equal a serial solver's values.
TEST(VtkSeries, DistributedSolverFieldsMatchSerialRun) {
  const Communicator comm;
  bplbm::FlowCase c = bplbm::flow_case("channel_2d");
  c.steps = 30;
  auto fluid = bplbm::make_flow<lbm::D2Q9>(comm, c);
  fluid->run(c.steps);
  const std::string dir = test_directory(comm, "solver");
  VtkSeriesWriter writer(comm, dir, "channel", fluid->decomposition());
  const std::string file = writer.write(c.steps, 1.0, fluid->output_fields());
  if (comm.rank() != 0) return;
  auto serial = bplbm::make_flow<lbm::D2Q9>(Communicator::self(), c);
  serial->run(c.steps);
  vtkNew<vtkXMLPImageDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkCellData* data = reader->GetOutput()->GetCellData();
  vtkDataArray* rho = data->GetArray("density");
  vtkDataArray* p = data->GetArray("pressure");
  vtkDataArray* u = data->GetArray("velocity");
  vtkDataArray* solid = data->GetArray("solid_fraction");
  ASSERT_TRUE(rho && p && u && solid);
  ASSERT_EQ(rho->GetNumberOfTuples(), vtkIdType(c.size[0]) * c.size[1]);
  long mismatches = 0, solid_cells = 0;
  vtkIdType id = 0;
  for (int y = 0; y < c.size[1]; ++y)
    for (int x = 0; x < c.size[0]; ++x, ++id) {
      const auto& s = serial->solver();
      const auto v = s.velocity(x, y);
      const bool is_solid = s.block().flag(x, y, 0) == lbm::solid;
      solid_cells += is_solid;
      mismatches += rho->GetComponent(id, 0) != s.density(x, y);
      mismatches += p->GetComponent(id, 0) != s.pressure(x, y);
      for (int a = 0; a < 3; ++a) mismatches += u->GetComponent(id, a) != v[a];
      mismatches += solid->GetComponent(id, 0) != (is_solid ? 1.0 : 0.0);
    }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(solid_cells, 50);  // the cylinder is in the file
}

// Error messages name the directory or the file that could not be written.
void expect_error_naming(const std::function<void()>& action, const std::string& path) {
  try {
    action();
    ADD_FAILURE() << "no error for " << path;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(VtkSeries, MissingDirectoryIsAClearError) {
  const Communicator comm;
  const Decomposition decomposition = bplbm::uneven_decomposition({8, 8, 1}, comm.size(), {});
  const std::string missing = "vtk_no_such_directory/out";
  expect_error_naming([&] { VtkSeriesWriter(comm, missing, "flow", decomposition); }, missing);
}

TEST(VtkSeries, ReadOnlyDirectoryIsAClearError) {
  const Communicator comm;
  const Decomposition decomposition = bplbm::uneven_decomposition({8, 8, 1}, comm.size(), {});
  std::string dir = test_directory(comm, "readonly");
  if (comm.rank() == 0) ::chmod(dir.c_str(), 0555);
  comm.barrier();
  // root ignores permission bits; /sys refuses new files even to root.
  if (::access(dir.c_str(), W_OK) == 0 && ::geteuid() == 0) dir = "/sys";
  const BlockFields fields(decomposition.box(comm.rank()), true, 0);
  VtkSeriesWriter writer(comm, dir, "flow", decomposition);
  expect_error_naming([&] { writer.write(0, 0.0, fields.views(true)); }, dir);
  VtkSeriesWriter single(comm, dir, "flow", decomposition, {}, VtkLayout::single_file);
  expect_error_naming([&] { single.write(0, 0.0, fields.views(true)); }, dir);
}

}  // namespace
