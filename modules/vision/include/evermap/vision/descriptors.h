// A row-major matrix of feature descriptors: binary (bytes, compared by
// Hamming distance) or float (compared by L2 distance).
#pragma once

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace evermap::vision {

enum class DescriptorKind : uint8_t {
  kBinary = 1,  // dims() bytes per row, Hamming distance (ORB: 32, AKAZE MLDB: 61)
  kFloat = 2,   // dims() floats per row, L2 distance (SIFT: 128)
};

std::string_view DescriptorKindName(DescriptorKind kind);

class DescriptorMatrix {
 public:
  // An empty binary matrix of 32-byte rows (ORB's size).
  DescriptorMatrix() = default;
  // Preconditions (asserted): dims > 0.
  DescriptorMatrix(DescriptorKind kind, int dims) : kind_(kind), dims_(dims) { assert(dims > 0); }

  DescriptorKind kind() const { return kind_; }
  bool is_binary() const { return kind_ == DescriptorKind::kBinary; }
  // Bytes per row (binary) or floats per row (float).
  int dims() const { return dims_; }
  size_t rows() const { return rows_; }
  bool empty() const { return rows_ == 0; }

  void Reserve(size_t rows);
  // Appends one row; `row.size()` must equal dims() and the kind must match.
  void AppendBinary(std::span<const uint8_t> row);
  void AppendFloat(std::span<const float> row);

  std::span<const uint8_t> BinaryRow(size_t i) const {
    assert(is_binary() && i < rows_);
    return {binary_.data() + i * static_cast<size_t>(dims_), static_cast<size_t>(dims_)};
  }
  std::span<const float> FloatRow(size_t i) const {
    assert(!is_binary() && i < rows_);
    return {float_.data() + i * static_cast<size_t>(dims_), static_cast<size_t>(dims_)};
  }
  // All rows back to back.
  std::span<const uint8_t> binary_data() const { return binary_; }
  std::span<const float> float_data() const { return float_; }

  // Same kind, dims and contents.
  friend bool operator==(const DescriptorMatrix&, const DescriptorMatrix&) = default;

 private:
  DescriptorKind kind_ = DescriptorKind::kBinary;
  int dims_ = 32;
  size_t rows_ = 0;
  std::vector<uint8_t> binary_;
  std::vector<float> float_;
};

}  // namespace evermap::vision
