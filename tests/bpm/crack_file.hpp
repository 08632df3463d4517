// Reads back the crack files fix bpm/bond writes (liggghts_fix/bpm_vtk.h) with VTK's reader.
#ifndef BPLBM_TESTS_BPM_CRACK_FILE_HPP
#define BPLBM_TESTS_BPM_CRACK_FILE_HPP

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <string>
#include <vector>

namespace bplbm_test {

struct CrackSegment {
  long step, id_a, id_b, mode;
  double x[3];  // the segment's midpoint: the contact point
  double width, time;
  double normal[3];  // the contact normal
  double end[2][3];
};

// The segments of one .vtp of a crack series, in file order (empty if it cannot be read).
inline std::vector<CrackSegment> read_crack_file(const std::string& path) {
  std::vector<CrackSegment> out;
  vtkNew<vtkXMLPolyDataReader> reader;
  if (!reader->CanReadFile(path.c_str())) return out;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* data = reader->GetOutput();
  vtkCellData* cells = data->GetCellData();
  const char* names[] = {"step", "id_a", "id_b", "mode", "width", "time", "normal"};
  vtkDataArray* arrays[7];
  for (int a = 0; a < 7; ++a)
    if (!(arrays[a] = cells->GetArray(names[a]))) return out;
  const vtkIdType n = data->GetNumberOfCells();
  if (data->GetNumberOfPoints() != 2 * n) return out;
  for (vtkIdType k = 0; k < n; ++k) {
    CrackSegment s{};
    s.step = static_cast<long>(arrays[0]->GetTuple1(k));
    s.id_a = static_cast<long>(arrays[1]->GetTuple1(k));
    s.id_b = static_cast<long>(arrays[2]->GetTuple1(k));
    s.mode = static_cast<long>(arrays[3]->GetTuple1(k));
    s.width = arrays[4]->GetTuple1(k);
    s.time = arrays[5]->GetTuple1(k);
    arrays[6]->GetTuple(k, s.normal);
    data->GetPoint(2 * k, s.end[0]);
    data->GetPoint(2 * k + 1, s.end[1]);
    for (int d = 0; d < 3; ++d) s.x[d] = 0.5 * (s.end[0][d] + s.end[1][d]);
    out.push_back(s);
  }
  return out;
}

}  // namespace bplbm_test

#endif
