#include "evermap/vision/descriptors.h"

namespace evermap::vision {

std::string_view DescriptorKindName(DescriptorKind kind) {
  switch (kind) {
    case DescriptorKind::kBinary:
      return "binary";
    case DescriptorKind::kFloat:
      return "float";
  }
  return "unknown";
}

void DescriptorMatrix::Reserve(size_t rows) {
  if (is_binary()) {
    binary_.reserve(rows * static_cast<size_t>(dims_));
  } else {
    float_.reserve(rows * static_cast<size_t>(dims_));
  }
}

void DescriptorMatrix::AppendBinary(std::span<const uint8_t> row) {
  assert(is_binary() && row.size() == static_cast<size_t>(dims_));
  binary_.insert(binary_.end(), row.begin(), row.end());
  ++rows_;
}

void DescriptorMatrix::AppendFloat(std::span<const float> row) {
  assert(!is_binary() && row.size() == static_cast<size_t>(dims_));
  float_.insert(float_.end(), row.begin(), row.end());
  ++rows_;
}

}  // namespace evermap::vision
