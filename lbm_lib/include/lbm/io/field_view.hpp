// A read-only view of one named field over a block's owned cells, for output.
//
// Component c of owned cell (i, j, k) (indices relative to the block's owned box, x innermost)
// is components[c][i * stride_x + j * stride_y + k * stride_z]. Arrays over the owned box
// have stride_y = nx * stride_x and stride_z = nx * ny * stride_x (the default, stride 0);
// interleaved vectors (u[3 * cell + c]) have stride_x = 3; a block that stores ghost layers
// passes a pointer to its first owned cell and its padded strides.
#ifndef LBM_IO_FIELD_VIEW_HPP
#define LBM_IO_FIELD_VIEW_HPP

#include <cstdint>
#include <string>
#include <vector>

namespace lbm::io {

struct FieldView {
  std::string name;
  // One pointer for a scalar, two or three for a vector (a 2D vector gets z = 0 in the file).
  std::vector<const double*> components;
  std::int64_t stride_x = 1;
  std::int64_t stride_y = 0;  // 0: dense over the owned box
  std::int64_t stride_z = 0;
};

inline FieldView scalar_field(std::string name, const double* values) {
  return {std::move(name), {values}};
}

inline FieldView vector_field(std::string name, std::vector<const double*> components) {
  return {std::move(name), std::move(components)};
}

}  // namespace lbm::io

#endif
