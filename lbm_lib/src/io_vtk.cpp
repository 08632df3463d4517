// VTK output (lbm/io/vtk_writer.hpp). Built only with VTK (LBM_WITH_VTK).
#ifdef LBM_WITH_VTK

#include <sys/stat.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkXMLImageDataWriter.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "lbm/io/atomic_file.hpp"
#include "lbm/io/vtk_writer.hpp"

namespace lbm::io {

namespace {

// VTK stores vectors with three components; a 2D vector is padded with z = 0.
int file_components(const FieldView& field) {
  return field.components.size() == 1 ? 1 : 3;
}

void check_field(const FieldView& field) {
  const std::size_t n = field.components.size();
  if (n < 1 || n > 3)
    throw std::invalid_argument("VTK field '" + field.name + "' has " + std::to_string(n) +
                                " components; allowed are 1 (scalar), 2 or 3 (vector)");
  for (const double* c : field.components)
    if (!c) throw std::invalid_argument("VTK field '" + field.name + "' has a null component");
}

// The field's values over `box`, tuple-interleaved as VTK stores them (x innermost).
std::vector<double> interleave(const FieldView& field, const Box& box) {
  const int nx = mpi::extent(box, 0), ny = mpi::extent(box, 1), nz = mpi::extent(box, 2);
  const std::int64_t sx = field.stride_x;
  const std::int64_t sy = field.stride_y ? field.stride_y : nx * sx;
  const std::int64_t sz = field.stride_z ? field.stride_z : std::int64_t(nx) * ny * sx;
  const int stored = int(field.components.size()), written = file_components(field);
  std::vector<double> tuples(std::size_t(mpi::cell_count(box)) * written, 0.0);
  std::size_t t = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i, ++t)
        for (int c = 0; c < stored; ++c)
          tuples[t * written + c] = field.components[c][i * sx + j * sy + k * sz];
  return tuples;
}

bool is_2d(const std::array<int, 3>& global_size) {
  return global_size[2] == 1;
}

// VTK point extent of the cells in `box` (each lattice node is a cell).
std::array<int, 6> point_extent(const Box& box, bool two_d) {
  return {int(box.lo[0]), int(box.hi[0]), int(box.lo[1]),
          int(box.hi[1]), int(box.lo[2]), int(two_d ? box.lo[2] : box.hi[2])};
}

// Origin of the image: node (0,0,0) minus half a spacing, so cells are centred on nodes.
std::array<double, 3> image_origin(const VtkGeometry& g, bool two_d) {
  const double half = 0.5 * g.spacing;
  return {g.origin[0] - half, g.origin[1] - half, g.origin[2] - (two_d ? 0.0 : half)};
}

std::string join_numbers(const double* v, int n) {
  std::ostringstream out;
  out << std::setprecision(17);
  for (int i = 0; i < n; ++i) out << (i ? " " : "") << v[i];
  return out.str();
}

std::string join_numbers(const std::array<int, 6>& v) {
  std::ostringstream out;
  for (int i = 0; i < 6; ++i) out << (i ? " " : "") << v[i];
  return out.str();
}

// Encodes an image of `box` holding `arrays` (already interleaved, in field order) as a
// binary (raw appended), zlib-compressed .vti document.
std::string encode_vti(const std::vector<FieldView>& fields,
                       const std::vector<std::vector<double>>& arrays, const Box& box,
                       const VtkGeometry& geometry, bool two_d) {
  vtkNew<vtkImageData> image;
  const auto extent = point_extent(box, two_d);
  image->SetExtent(extent[0], extent[1], extent[2], extent[3], extent[4], extent[5]);
  const auto origin = image_origin(geometry, two_d);
  image->SetOrigin(origin[0], origin[1], origin[2]);
  image->SetSpacing(geometry.spacing, geometry.spacing, geometry.spacing);
  for (std::size_t f = 0; f < fields.size(); ++f) {
    vtkNew<vtkDoubleArray> array;
    array->SetName(fields[f].name.c_str());
    array->SetNumberOfComponents(file_components(fields[f]));
    array->SetNumberOfTuples(mpi::cell_count(box));
    std::copy(arrays[f].begin(), arrays[f].end(), array->GetPointer(0));
    image->GetCellData()->AddArray(array);
  }
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(image);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetCompressorTypeToZLib();
  writer->SetCompressionLevel(1);  // fast; most of the gain of zlib on smooth fields
  writer->SetHeaderTypeToUInt64();
  writer->WriteToOutputStringOn();
  if (writer->Write() != 1)
    throw std::runtime_error("VTK could not encode an image of " +
                             std::to_string(mpi::cell_count(box)) + " cells");
  return writer->GetOutputString();
}

}  // namespace

VtkSeriesWriter::VtkSeriesWriter(const mpi::Communicator& comm, std::string directory,
                                 std::string name, const mpi::Decomposition& decomposition,
                                 VtkGeometry geometry, VtkLayout layout)
    : comm_(comm),
      directory_(std::move(directory)),
      name_(std::move(name)),
      decomposition_(decomposition),
      geometry_(geometry),
      layout_(layout) {
  if (decomposition.ranks() != comm.size())
    throw std::invalid_argument("VtkSeriesWriter: decomposition has " +
                                std::to_string(decomposition.ranks()) + " blocks for " +
                                std::to_string(comm.size()) + " ranks");
  if (!(geometry.spacing > 0.0))
    throw std::invalid_argument("VtkSeriesWriter: spacing " + std::to_string(geometry.spacing) +
                                " must be > 0");
  std::string error;
  try {
    require_directory(directory_, "VTK output");
  } catch (const std::exception& e) {
    error = e.what();
  }
  comm_.throw_if_any_failed(error);
  if (comm_.rank() == 0) read_existing_pvd();
}

std::string VtkSeriesWriter::pvd_path() const {
  return directory_ + "/" + name_ + ".pvd";
}

std::string VtkSeriesWriter::step_name(long step) const {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%06ld", step);
  return name_ + "_" + digits;
}

std::string VtkSeriesWriter::write(long step, double time, const std::vector<FieldView>& fields) {
  for (const auto& field : fields) check_field(field);
  std::string top_file;
  if (layout_ == VtkLayout::single_file) {
    top_file = write_single(step, fields);
  } else {
    // The step's piece directory first (rank 0), then every rank's piece, then the .pvti.
    const std::string piece_directory = directory_ + "/" + step_name(step);
    std::string error;
    if (comm_.rank() == 0 && ::mkdir(piece_directory.c_str(), 0755) != 0 && errno != EEXIST)
      error =
          "cannot create VTK piece directory '" + piece_directory + "': " + std::strerror(errno);
    comm_.throw_if_any_failed(error);
    try {
      write_piece(step, fields);
    } catch (const std::exception& e) {
      error = e.what();
    }
    comm_.throw_if_any_failed(error);
    top_file = write_pvti(step, fields);
  }
  // Only a complete step enters the series.
  std::string error;
  if (comm_.rank() == 0) {
    std::vector<Entry> kept;
    for (const auto& e : entries_)
      if (e.step < step) kept.push_back(e);
    kept.push_back({step, time, top_file});
    entries_ = std::move(kept);
    try {
      write_pvd();
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  comm_.throw_if_any_failed(error);
  return directory_ + "/" + top_file;
}

void VtkSeriesWriter::write_piece(long step, const std::vector<FieldView>& fields) const {
  const Box box = decomposition_.box(comm_.rank());
  std::vector<std::vector<double>> arrays;
  for (const auto& field : fields) arrays.push_back(interleave(field, box));
  char rank[32];
  std::snprintf(rank, sizeof rank, "_r%04d.vti", comm_.rank());
  const std::string path = directory_ + "/" + step_name(step) + "/" + step_name(step) + rank;
  write_file_atomically(
      path, encode_vti(fields, arrays, box, geometry_, is_2d(decomposition_.global_size())));
}

std::string VtkSeriesWriter::write_pvti(long step, const std::vector<FieldView>& fields) const {
  const std::string file = step_name(step) + ".pvti";
  std::string error;
  if (comm_.rank() == 0) {
    const bool two_d = is_2d(decomposition_.global_size());
    const Box whole = decomposition_.whole();
    const auto origin = image_origin(geometry_, two_d);
    const double spacing[3] = {geometry_.spacing, geometry_.spacing, geometry_.spacing};
    std::ostringstream xml;
    xml << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"PImageData\" version=\"1.0\" byte_order=\"LittleEndian\" "
           "header_type=\"UInt64\">\n"
        << "  <PImageData WholeExtent=\"" << join_numbers(point_extent(whole, two_d))
        << "\" GhostLevel=\"0\" Origin=\"" << join_numbers(origin.data(), 3) << "\" Spacing=\""
        << join_numbers(spacing, 3) << "\" Direction=\"1 0 0 0 1 0 0 0 1\">\n"
        << "    <PCellData>\n";
    for (const auto& field : fields)
      xml << "      <PDataArray type=\"Float64\" Name=\"" << field.name
          << "\" NumberOfComponents=\"" << file_components(field) << "\"/>\n";
    xml << "    </PCellData>\n";
    for (int r = 0; r < comm_.size(); ++r) {
      char piece[32];
      std::snprintf(piece, sizeof piece, "_r%04d.vti", r);
      xml << "    <Piece Extent=\"" << join_numbers(point_extent(decomposition_.box(r), two_d))
          << "\" Source=\"" << step_name(step) << "/" << step_name(step) << piece << "\"/>\n";
    }
    xml << "  </PImageData>\n</VTKFile>\n";
    try {
      write_file_atomically(directory_ + "/" + file, xml.str());
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  comm_.throw_if_any_failed(error);
  return file;
}

std::string VtkSeriesWriter::write_single(long step, const std::vector<FieldView>& fields) const {
  // Gather every field on rank 0 and scatter the blocks into global arrays (small runs only).
  const Box whole = decomposition_.whole();
  std::vector<std::vector<double>> arrays;
  for (const auto& field : fields) {
    const std::vector<double> gathered =
        comm_.gather(interleave(field, decomposition_.box(comm_.rank())), 0);
    if (comm_.rank() != 0) continue;
    const int nc = file_components(field);
    std::vector<double> global(std::size_t(mpi::cell_count(whole)) * nc);
    std::size_t t = 0;
    for (int r = 0; r < comm_.size(); ++r) {
      const Box b = decomposition_.box(r);
      for (int k = b.lo[2]; k < b.hi[2]; ++k)
        for (int j = b.lo[1]; j < b.hi[1]; ++j)
          for (int i = b.lo[0]; i < b.hi[0]; ++i, ++t) {
            const std::size_t g = i + std::size_t(mpi::extent(whole, 0)) *
                                          (j + std::size_t(mpi::extent(whole, 1)) * k);
            std::copy_n(&gathered[t * nc], nc, &global[g * nc]);
          }
    }
    arrays.push_back(std::move(global));
  }
  const std::string file = step_name(step) + ".vti";
  std::string error;
  if (comm_.rank() == 0) {
    try {
      write_file_atomically(
          directory_ + "/" + file,
          encode_vti(fields, arrays, whole, geometry_, is_2d(decomposition_.global_size())));
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  comm_.throw_if_any_failed(error);
  return file;
}

void VtkSeriesWriter::write_pvd() const {
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n"
      << std::setprecision(17);
  for (const auto& e : entries_)
    xml << "    <DataSet timestep=\"" << e.time << "\" group=\"\" part=\"0\" file=\"" << e.file
        << "\"/>\n";
  xml << "  </Collection>\n</VTKFile>\n";
  write_file_atomically(pvd_path(), xml.str());
}

// Continues the series of an earlier run (restart): keeps the entries this writer made.
void VtkSeriesWriter::read_existing_pvd() {
  std::ifstream in(pvd_path());
  if (!in) return;
  const std::regex special(R"([.^$|()\[\]{}*+?\\])");
  const std::string name = std::regex_replace(name_, special, R"(\$&)");
  const std::regex dataset("<DataSet timestep=\"([^\"]+)\"[^>]*file=\"(" + name +
                           "_([0-9]+)\\.p?vti)\"");
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_search(line, m, dataset))
      entries_.push_back({std::stol(m[3].str()), std::stod(m[1].str()), m[2].str()});
  }
}

}  // namespace lbm::io

#endif  // LBM_WITH_VTK
