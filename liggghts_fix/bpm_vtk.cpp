#include "bpm_vtk.h"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "lbm/io/atomic_file.hpp"

#ifdef LBM_WITH_VTK
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt64Array.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUtilities.h>
#endif

namespace bplbm::bpm {

#ifdef LBM_WITH_VTK

namespace {

template <class Array>
Array* add_cell_array(vtkPolyData* data, const char* name, std::size_t n, int components = 1) {
  vtkNew<Array> array;
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(static_cast<vtkIdType>(n));
  data->GetCellData()->AddArray(array);
  return array;  // held by the cell data
}

// `count` points in double precision.
vtkSmartPointer<vtkPoints> double_points(std::size_t count) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(count));
  return points;
}

// Lines between point 2k and 2k + 1, k = 0 .. n - 1.
void set_lines(vtkPolyData* data, vtkPoints* points, std::size_t n) {
  vtkNew<vtkCellArray> lines;
  for (std::size_t k = 0; k < n; ++k) {
    const vtkIdType ends[2] = {static_cast<vtkIdType>(2 * k), static_cast<vtkIdType>(2 * k + 1)};
    lines->InsertNextCell(2, ends);
  }
  data->SetPoints(points);
  data->SetLines(lines);
}

// Binary (raw appended), zlib-compressed XML PolyData, as the fluid's image data
// (lbm_lib/src/io_vtk.cpp).
std::string encode(vtkPolyData* data) {
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(data);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetCompressorTypeToZLib();
  writer->SetHeaderTypeToUInt64();
  writer->WriteToOutputStringOn();
  if (writer->Write() != 1)
    throw std::runtime_error("VTK could not encode a PolyData of " +
                             std::to_string(data->GetNumberOfCells()) + " lines");
  return writer->GetOutputString();
}

// A unit vector in the contact plane of normal n (see crack_polydata).
void crack_direction(const double n[3], int dimension, double t[3]) {
  if (dimension == 2) {
    t[0] = -n[1];
    t[1] = n[0];
    t[2] = 0.0;
  } else {
    const bool along_z = std::fabs(n[2]) > 0.9;
    const double e[3] = {along_z ? 1.0 : 0.0, 0.0, along_z ? 0.0 : 1.0};
    t[0] = n[1] * e[2] - n[2] * e[1];
    t[1] = n[2] * e[0] - n[0] * e[2];
    t[2] = n[0] * e[1] - n[1] * e[0];
  }
  const double length = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
  for (int d = 0; d < 3; ++d) t[d] = length > 0.0 ? t[d] / length : 0.0;
}

}  // namespace

// The .pvd: a VTKFile of type Collection listing the steps' files, made with VTK's XML
// elements.
std::string PvdSeries::collection_xml(const std::vector<Entry>& entries) {
  vtkNew<vtkXMLDataElement> root;
  root->SetName("VTKFile");
  root->SetAttribute("type", "Collection");
  root->SetAttribute("version", "0.1");
  root->SetAttribute("byte_order", "LittleEndian");
  vtkNew<vtkXMLDataElement> collection;
  collection->SetName("Collection");
  for (const Entry& e : entries) {
    vtkNew<vtkXMLDataElement> dataset;
    dataset->SetName("DataSet");
    std::ostringstream time;
    time << std::setprecision(17) << e.time;
    dataset->SetAttribute("timestep", time.str().c_str());
    dataset->SetAttribute("group", "");
    dataset->SetAttribute("part", "0");
    dataset->SetAttribute("file", e.file.c_str());
    collection->AddNestedElement(dataset);
  }
  root->AddNestedElement(collection);
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n";
  vtkIndent indent;
  vtkXMLUtilities::FlattenElement(root, xml, &indent, 0);
  return xml.str();
}

std::string crack_polydata(const std::vector<Break>& breaks, int dimension) {
  const std::size_t n = breaks.size();
  vtkNew<vtkPolyData> data;
  const vtkSmartPointer<vtkPoints> points = double_points(2 * n);
  auto* mode = add_cell_array<vtkIntArray>(data, "mode", n);
  auto* step = add_cell_array<vtkTypeInt64Array>(data, "step", n);
  auto* time = add_cell_array<vtkDoubleArray>(data, "time", n);
  auto* width = add_cell_array<vtkDoubleArray>(data, "width", n);
  auto* id_a = add_cell_array<vtkIntArray>(data, "id_a", n);
  auto* id_b = add_cell_array<vtkIntArray>(data, "id_b", n);
  auto* normal = add_cell_array<vtkDoubleArray>(data, "normal", n, 3);
  for (std::size_t k = 0; k < n; ++k) {
    const Break& b = breaks[k];
    double t[3];
    crack_direction(b.normal, dimension, t);
    const double h = 0.5 * b.width;
    points->SetPoint(2 * k, b.x[0] - h * t[0], b.x[1] - h * t[1], b.x[2] - h * t[2]);
    points->SetPoint(2 * k + 1, b.x[0] + h * t[0], b.x[1] + h * t[1], b.x[2] + h * t[2]);
    mode->SetValue(k, b.mode);
    step->SetValue(k, b.step);
    time->SetValue(k, b.time);
    width->SetValue(k, b.width);
    id_a->SetValue(k, b.tag_a);
    id_b->SetValue(k, b.tag_b);
    normal->SetTuple(static_cast<vtkIdType>(k), b.normal);
  }
  set_lines(data, points, n);
  return encode(data);
}

std::string grain_polydata(const std::vector<Grain>& grains) {
  const std::size_t n = grains.size();
  vtkNew<vtkPolyData> data;
  const vtkSmartPointer<vtkPoints> points = double_points(n);
  vtkNew<vtkCellArray> vertices;
  const auto point_array = [&](auto array, const char* name, int components) {
    array->SetName(name);
    array->SetNumberOfComponents(components);
    array->SetNumberOfTuples(static_cast<vtkIdType>(n));
    data->GetPointData()->AddArray(array);
    return array;
  };
  auto id = point_array(vtkSmartPointer<vtkIntArray>::New(), "id", 1);
  auto type = point_array(vtkSmartPointer<vtkIntArray>::New(), "type", 1);
  auto radius = point_array(vtkSmartPointer<vtkDoubleArray>::New(), "radius", 1);
  auto velocity = point_array(vtkSmartPointer<vtkDoubleArray>::New(), "velocity", 3);
  auto bonds = point_array(vtkSmartPointer<vtkIntArray>::New(), "intact_bonds", 1);
  for (std::size_t k = 0; k < n; ++k) {
    const Grain& g = grains[k];
    points->SetPoint(static_cast<vtkIdType>(k), g.x);
    const vtkIdType vertex = static_cast<vtkIdType>(k);
    vertices->InsertNextCell(1, &vertex);
    id->SetValue(k, g.id);
    type->SetValue(k, g.type);
    radius->SetValue(k, g.radius);
    velocity->SetTuple(k, g.v);
    bonds->SetValue(k, g.intact_bonds);
  }
  data->SetPoints(points);
  data->SetVerts(vertices);
  return encode(data);
}

std::string bond_polydata(const std::vector<BondLine>& bonds) {
  const std::size_t n = bonds.size();
  vtkNew<vtkPolyData> data;
  const vtkSmartPointer<vtkPoints> points = double_points(2 * n);
  auto* id_a = add_cell_array<vtkIntArray>(data, "id_a", n);
  auto* id_b = add_cell_array<vtkIntArray>(data, "id_b", n);
  for (std::size_t k = 0; k < n; ++k) {
    points->SetPoint(2 * k, bonds[k].a);
    points->SetPoint(2 * k + 1, bonds[k].b);
    id_a->SetValue(k, bonds[k].tag_a);
    id_b->SetValue(k, bonds[k].tag_b);
  }
  set_lines(data, points, n);
  return encode(data);
}

#else

std::string crack_polydata(const std::vector<Break>&, int) {
  throw std::runtime_error("bplbm was built without VTK (BPLBM_WITH_VTK=OFF): no .vtp output");
}

std::string grain_polydata(const std::vector<Grain>&) {
  throw std::runtime_error("bplbm was built without VTK (BPLBM_WITH_VTK=OFF): no .vtp output");
}

std::string bond_polydata(const std::vector<BondLine>&) {
  throw std::runtime_error("bplbm was built without VTK (BPLBM_WITH_VTK=OFF): no .vtp output");
}

std::string PvdSeries::collection_xml(const std::vector<Entry>&) {
  throw std::runtime_error("bplbm was built without VTK (BPLBM_WITH_VTK=OFF): no .pvd output");
}

#endif

PvdSeries::PvdSeries(const std::string& path) : base_(path) {
  for (const char* extension : {".vtp", ".pvd"}) {
    const std::size_t n = base_.size();
    if (n > 4 && base_.compare(n - 4, 4, extension) == 0) base_.resize(n - 4);
  }
}

std::string PvdSeries::write(long step, double time, const std::string& bytes) {
  const std::string path = base_ + "_" + std::to_string(step) + ".vtp";
  lbm::io::write_file_atomically(path, bytes);
  while (!entries_.empty() && entries_.back().step >= step) entries_.pop_back();
  const std::size_t slash = path.find_last_of('/');
  entries_.push_back({step, time, slash == std::string::npos ? path : path.substr(slash + 1)});
  lbm::io::write_file_atomically(pvd_path(), collection_xml(entries_));
  return path;
}

}  // namespace bplbm::bpm
