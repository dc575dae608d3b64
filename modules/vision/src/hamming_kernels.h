// The Hamming-distance scan kernels behind MatchDescriptors (matching.h):
// one pass over query x train rows that records, per query row, the nearest
// and second-nearest train rows and, per train row, the nearest query row.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

#include "evermap/vision/matching.h"

namespace evermap::vision::internal {

inline constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();

// Nearest and second-nearest train rows of one query row.
struct RowBest {
  uint32_t d1 = kNone;
  uint32_t d2 = kNone;
  uint32_t j1 = kNone;
};
// Nearest query row of one train row.
struct ColBest {
  uint32_t d = kNone;
  uint32_t i = kNone;
};

inline uint64_t Load64(const uint8_t* p) {
  uint64_t v;
  std::memcpy(&v, p, 8);
  return v;
}

// Records distance d of pair (query i, train j); strict comparisons keep
// the lowest index on ties, as every kernel must.
inline void Update(uint32_t d, uint32_t i, uint32_t j, RowBest& row, ColBest& col) {
  if (d < row.d2) {
    if (d < row.d1) {
      row.d2 = row.d1;
      row.d1 = d;
      row.j1 = j;
    } else {
      row.d2 = d;
    }
  }
  if (d < col.d) {
    col.d = d;
    col.i = i;
  }
}

// Hamming distance of two n-byte rows.
uint32_t HammingAny(const uint8_t* a, const uint8_t* b, size_t n);

// The scan over nq x nt rows of 32 bytes with the given kernel (kAuto or an
// unavailable one: the fastest available). rows[nq] and cols[nt] must be
// initialised to RowBest{} / ColBest{}.
void Scan32(HammingKernel kernel, const uint8_t* q, size_t nq, const uint8_t* t, size_t nt,
            RowBest* rows, ColBest* cols);

}  // namespace evermap::vision::internal
