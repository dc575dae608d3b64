// Deterministic seeded mutation of fuzz inputs, for running the libFuzzer
// targets in CI without clang (seeded_mutation_main.cpp).
//
// Mutate(seed, step) returns the same bytes for the same (generator seed,
// input, step) on every run and every machine: the generator is splitmix64
// (no std:: distributions, whose results are implementation-defined), and
// the generator seed comes from the target's name (NameSeed). Each mutant is
// 1-4 stacked edits chosen from what breaks parsers of binary and text
// formats: a flipped bit; a byte set to 0x00, 0xff or a random value; an
// interesting integer (0, 1, 0x7f, 0x80, 0xff, 0x7fff, 0xffff, 0x7fffffff,
// 0x80000000, 0xffffffff, 0x7fffffffffffffff, 0xffffffffffffffff, the input's
// length and length +- 1) overwritten or inserted as 1/2/4/8 little- or
// big-endian bytes or as a LEB128 varint; a truncation; a range deleted or
// duplicated; random bytes inserted; a range of another seed spliced in;
// a text token inserted or overwritten ("nan", "-1", "1e400", a 20-digit
// number, quotes, brackets, a newline...). Mutants are capped at max_len.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace evermap::fuzz {

// FNV-1a of the name: the generator seed of a target.
uint64_t NameSeed(std::string_view name);

// splitmix64 (Steele, Lea, Flood 2014): small, fast, fully specified.
class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t seed) : state_(seed) {}
  uint64_t Next() {
    uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  // Uniform enough in [0, n) for n > 0 (modulo bias is irrelevant here).
  size_t Below(size_t n) { return static_cast<size_t>(Next() % n); }

 private:
  uint64_t state_;
};

class Mutator {
 public:
  // `corpus` (the seeds, for splicing) must outlive the mutator.
  Mutator(uint64_t seed, std::span<const std::vector<uint8_t>> corpus, size_t max_len)
      : seed_(seed), corpus_(corpus), max_len_(max_len) {}

  // Mutant number `step` of corpus[index]; depends only on the seed, the
  // corpus and (index, step).
  std::vector<uint8_t> Mutate(size_t index, uint64_t step) const;

 private:
  void EditOnce(std::vector<uint8_t>& data, SplitMix64& rng) const;

  uint64_t seed_;
  std::span<const std::vector<uint8_t>> corpus_;
  size_t max_len_;
};

}  // namespace evermap::fuzz
