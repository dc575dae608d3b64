#include "hamming_kernels.h"

#include <algorithm>
#include <bit>
#include <vector>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

namespace evermap::vision {
namespace internal {
namespace {

// The 32-byte scan; always inlined into the two target-specific copies below
// so that __builtin_popcountll becomes one instruction where the CPU has it.
[[gnu::always_inline]] inline void Scan32Body(const uint8_t* q, size_t nq, const uint8_t* t,
                                              size_t nt, RowBest* rows, ColBest* cols) {
  for (size_t i = 0; i < nq; ++i) {
    const uint8_t* qi = q + 32 * i;
    const uint64_t q0 = Load64(qi), q1 = Load64(qi + 8), q2 = Load64(qi + 16), q3 = Load64(qi + 24);
    RowBest row;
    const uint8_t* tj = t;
    for (size_t j = 0; j < nt; ++j, tj += 32) {
      const uint32_t d = static_cast<uint32_t>(
          __builtin_popcountll(q0 ^ Load64(tj)) + __builtin_popcountll(q1 ^ Load64(tj + 8)) +
          __builtin_popcountll(q2 ^ Load64(tj + 16)) + __builtin_popcountll(q3 ^ Load64(tj + 24)));
      Update(d, static_cast<uint32_t>(i), static_cast<uint32_t>(j), row, cols[j]);
    }
    rows[i] = row;
  }
}

#if defined(__x86_64__) && defined(__GNUC__)
[[gnu::target("popcnt")]] void Scan32Popcnt(const uint8_t* q, size_t nq, const uint8_t* t,
                                            size_t nt, RowBest* rows, ColBest* cols) {
  Scan32Body(q, nq, t, nt, rows, cols);
}

// AVX-512 (VPOPCNTDQ) kernel: train rows are transposed into blocks of 8
// rows stored word-major (word k of rows 8b .. 8b+7 side by side), so one
// 512-bit XOR + VPOPCNTQ handles word k of 8 pairs and four of them give 8
// distances with no horizontal sums. Each lane keeps its own best, second
// best and best index; lanes are merged per query row at the end. Lane l
// sees train rows 8b + l in increasing order, and ties are broken towards the
// lowest index both within and across lanes, so results equal the scalar
// kernel's exactly (tested).
[[gnu::target("avx512f,avx512vpopcntdq")]] void Scan32Avx512(const uint8_t* q, size_t nq,
                                                             const uint8_t* t, size_t nt,
                                                             RowBest* rows, ColBest* cols) {
  const size_t blocks = (nt + 7) / 8;
  std::vector<uint64_t> soa(blocks * 32, 0);
  // Column bests in lane layout too (copied into `cols` at the end).
  std::vector<uint64_t> col_d(blocks * 8, kNone), col_i(blocks * 8, kNone);
  for (size_t j = 0; j < nt; ++j) {
    for (size_t k = 0; k < 4; ++k) soa[(j / 8) * 32 + k * 8 + j % 8] = Load64(t + 32 * j + 8 * k);
  }
  const uint64_t big = kNone;
  const __m512i lane = _mm512_set_epi64(7, 6, 5, 4, 3, 2, 1, 0);
  const __m512i none = _mm512_set1_epi64(static_cast<long long>(big));
  const unsigned tail = static_cast<unsigned>(nt % 8);
  const __mmask8 last_valid = tail == 0 ? __mmask8(0xff) : static_cast<__mmask8>((1u << tail) - 1);
  for (size_t i = 0; i < nq; ++i) {
    const uint8_t* qi = q + 32 * i;
    const __m512i q0 = _mm512_set1_epi64(static_cast<long long>(Load64(qi)));
    const __m512i q1 = _mm512_set1_epi64(static_cast<long long>(Load64(qi + 8)));
    const __m512i q2 = _mm512_set1_epi64(static_cast<long long>(Load64(qi + 16)));
    const __m512i q3 = _mm512_set1_epi64(static_cast<long long>(Load64(qi + 24)));
    __m512i best1 = none, best2 = none, idx1 = none;
    const __m512i ivec = _mm512_set1_epi64(static_cast<long long>(i));
    for (size_t b = 0; b < blocks; ++b) {
      const uint64_t* blk = soa.data() + 32 * b;
      __m512i d = _mm512_popcnt_epi64(_mm512_xor_si512(q0, _mm512_loadu_si512(blk)));
      d = _mm512_add_epi64(d, _mm512_popcnt_epi64(_mm512_xor_si512(q1, _mm512_loadu_si512(blk + 8))));
      d = _mm512_add_epi64(d, _mm512_popcnt_epi64(_mm512_xor_si512(q2, _mm512_loadu_si512(blk + 16))));
      d = _mm512_add_epi64(d, _mm512_popcnt_epi64(_mm512_xor_si512(q3, _mm512_loadu_si512(blk + 24))));
      const __mmask8 valid = b + 1 == blocks ? last_valid : __mmask8(0xff);
      d = _mm512_mask_mov_epi64(none, valid, d);
      const __m512i jvec = _mm512_add_epi64(lane, _mm512_set1_epi64(static_cast<long long>(8 * b)));
      // best2 = min(best2, max(best1, d)); best1 = min(best1, d). Written with
      // compare + masked moves: GCC 12's _mm512_min/max_epu64 trip
      // -Wmaybe-uninitialized inside its own header.
      const __mmask8 better = _mm512_cmplt_epu64_mask(d, best1);
      const __m512i larger = _mm512_mask_mov_epi64(d, better, best1);
      best2 = _mm512_mask_mov_epi64(best2, _mm512_cmplt_epu64_mask(larger, best2), larger);
      best1 = _mm512_mask_mov_epi64(best1, better, d);
      idx1 = _mm512_mask_mov_epi64(idx1, better, jvec);
      // Column bests of these 8 train rows, where this query is nearer.
      const __m512i cd = _mm512_loadu_si512(col_d.data() + 8 * b);
      const __mmask8 col_better = _mm512_mask_cmplt_epu64_mask(valid, d, cd);
      _mm512_mask_storeu_epi64(col_d.data() + 8 * b, col_better, d);
      _mm512_mask_storeu_epi64(col_i.data() + 8 * b, col_better, ivec);
    }
    uint64_t b1[8], b2[8], j1[8];
    _mm512_storeu_si512(b1, best1);
    _mm512_storeu_si512(b2, best2);
    _mm512_storeu_si512(j1, idx1);
    int w = 0;
    for (int l = 1; l < 8; ++l) {
      if (b1[l] < b1[w] || (b1[l] == b1[w] && j1[l] < j1[w])) w = l;
    }
    RowBest row;
    row.d1 = static_cast<uint32_t>(b1[w]);
    row.j1 = static_cast<uint32_t>(j1[w]);
    uint64_t second = b2[w];
    for (int l = 0; l < 8; ++l) {
      if (l != w) second = std::min(second, b1[l]);
    }
    row.d2 = static_cast<uint32_t>(second);
    rows[i] = row;
  }
  for (size_t j = 0; j < nt; ++j) {
    cols[j] = {static_cast<uint32_t>(col_d[j]), static_cast<uint32_t>(col_i[j])};
  }
}

bool HavePopcnt() {
  static const bool have = __builtin_cpu_supports("popcnt");
  return have;
}
bool HaveAvx512Popcnt() {
  static const bool have =
      __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vpopcntdq");
  return have;
}
#endif

void Scan32Portable(const uint8_t* q, size_t nq, const uint8_t* t, size_t nt, RowBest* rows,
                    ColBest* cols) {
  Scan32Body(q, nq, t, nt, rows, cols);
}

}  // namespace

void Scan32(HammingKernel kernel, const uint8_t* q, size_t nq, const uint8_t* t, size_t nt,
            RowBest* rows, ColBest* cols) {
  if (kernel == HammingKernel::kAuto || !HammingKernelAvailable(kernel)) {
    kernel = HammingKernelAvailable(HammingKernel::kAvx512)   ? HammingKernel::kAvx512
             : HammingKernelAvailable(HammingKernel::kPopcnt) ? HammingKernel::kPopcnt
                                                              : HammingKernel::kPortable;
  }
  switch (kernel) {
#if defined(__x86_64__) && defined(__GNUC__)
    case HammingKernel::kAvx512:
      return Scan32Avx512(q, nq, t, nt, rows, cols);
    case HammingKernel::kPopcnt:
      return Scan32Popcnt(q, nq, t, nt, rows, cols);
#endif
    default:
      return Scan32Portable(q, nq, t, nt, rows, cols);
  }
}


uint32_t HammingAny(const uint8_t* a, const uint8_t* b, size_t n) {
  uint32_t d = 0;
  size_t k = 0;
  for (; k + 8 <= n; k += 8) d += static_cast<uint32_t>(std::popcount(Load64(a + k) ^ Load64(b + k)));
  for (; k < n; ++k) d += static_cast<uint32_t>(std::popcount(static_cast<uint8_t>(a[k] ^ b[k])));
  return d;
}

}  // namespace internal

bool HammingKernelAvailable(HammingKernel kernel) {
  switch (kernel) {
    case HammingKernel::kAuto:
    case HammingKernel::kPortable:
      return true;
#if defined(__x86_64__) && defined(__GNUC__)
    case HammingKernel::kPopcnt:
      return internal::HavePopcnt();
    case HammingKernel::kAvx512:
      return internal::HaveAvx512Popcnt();
#else
    default:
      return false;
#endif
  }
  return false;
}

}  // namespace evermap::vision
