#include "seeded_mutation.h"

#include <algorithm>
#include <array>
#include <string_view>

namespace evermap::fuzz {
namespace {

constexpr std::array<uint64_t, 12> kInteresting = {
    0, 1, 0x7f, 0x80, 0xff, 0x7fff, 0xffff, 0x7fffffff, 0x80000000, 0xffffffff,
    0x7fffffffffffffffULL, 0xffffffffffffffffULL};

constexpr std::array<std::string_view, 22> kTokens = {
    "nan", "inf", "-inf", "-1", "0", "-0", "1e400", "1e-400", "4294967296", "18446744073709551616",
    "9223372036854775807", "0x10", "\n", "\r\n", " ", "\"", "\\", "{", "}", "[]", ",", "\xff\xfe"};

std::vector<uint8_t> IntegerBytes(uint64_t v, SplitMix64& rng) {
  std::vector<uint8_t> out;
  const size_t form = rng.Below(9);
  if (form == 8) {  // LEB128, as evermap's VarU64
    do {
      const uint8_t b = v & 0x7f;
      v >>= 7;
      out.push_back(static_cast<uint8_t>(b | (v != 0 ? 0x80 : 0)));
    } while (v != 0);
    return out;
  }
  const size_t width = size_t{1} << (form % 4);  // 1, 2, 4, 8
  for (size_t i = 0; i < width; ++i) out.push_back(static_cast<uint8_t>(v >> (8 * i)));
  if (form >= 4) std::reverse(out.begin(), out.end());  // big-endian
  return out;
}

}  // namespace

uint64_t NameSeed(std::string_view name) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : name) {
    h ^= static_cast<uint8_t>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

void Mutator::EditOnce(std::vector<uint8_t>& data, SplitMix64& rng) const {
  const size_t n = data.size();
  const auto pos = [&] { return n == 0 ? size_t{0} : rng.Below(n); };
  const auto insert = [&](size_t at, std::span<const uint8_t> bytes) {
    data.insert(data.begin() + static_cast<std::ptrdiff_t>(at), bytes.begin(), bytes.end());
  };
  const auto overwrite = [&](size_t at, std::span<const uint8_t> bytes) {
    for (size_t i = 0; i < bytes.size() && at + i < n; ++i) data[at + i] = bytes[i];
  };
  switch (rng.Below(n == 0 ? 1 : 12)) {
    case 0: {  // insert random bytes (the only edit of an empty input)
      std::vector<uint8_t> bytes(1 + rng.Below(8));
      for (uint8_t& b : bytes) b = static_cast<uint8_t>(rng.Next());
      insert(n == 0 ? 0 : rng.Below(n + 1), bytes);
      break;
    }
    case 1:
      data[pos()] ^= static_cast<uint8_t>(1u << rng.Below(8));
      break;
    case 2: {
      const uint8_t values[3] = {0x00, 0xff, static_cast<uint8_t>(rng.Next())};
      data[pos()] = values[rng.Below(3)];
      break;
    }
    case 3:
    case 4: {  // an interesting integer, overwritten or inserted
      const uint64_t lengths[3] = {n, n + 1, n - 1};
      const uint64_t v = rng.Below(4) == 0 ? lengths[rng.Below(3)] : kInteresting[rng.Below(kInteresting.size())];
      const std::vector<uint8_t> bytes = IntegerBytes(v, rng);
      if (rng.Below(2) == 0) {
        overwrite(pos(), bytes);
      } else {
        insert(rng.Below(n + 1), bytes);
      }
      break;
    }
    case 5:  // truncate
      data.resize(rng.Below(n));
      break;
    case 6: {  // delete a range
      const size_t at = pos();
      const size_t len = 1 + rng.Below(std::min<size_t>(n - at, 64));
      data.erase(data.begin() + static_cast<std::ptrdiff_t>(at), data.begin() + static_cast<std::ptrdiff_t>(at + len));
      break;
    }
    case 7: {  // duplicate a range somewhere
      const size_t at = pos();
      const size_t len = 1 + rng.Below(std::min<size_t>(n - at, 256));
      const std::vector<uint8_t> range(data.begin() + static_cast<std::ptrdiff_t>(at),
                                       data.begin() + static_cast<std::ptrdiff_t>(at + len));
      insert(rng.Below(n + 1), range);
      break;
    }
    case 8: {  // splice a range of another seed
      const std::vector<uint8_t>& other = corpus_[rng.Below(corpus_.size())];
      if (other.empty()) break;
      const size_t at = rng.Below(other.size());
      const size_t len = 1 + rng.Below(std::min<size_t>(other.size() - at, 256));
      const std::span<const uint8_t> range(other.data() + at, len);
      if (rng.Below(2) == 0) {
        overwrite(pos(), range);
      } else {
        insert(rng.Below(n + 1), range);
      }
      break;
    }
    case 9:
    case 10: {  // a text token
      const std::string_view t = kTokens[rng.Below(kTokens.size())];
      const std::span<const uint8_t> bytes(reinterpret_cast<const uint8_t*>(t.data()), t.size());
      if (rng.Below(2) == 0) {
        overwrite(pos(), bytes);
      } else {
        insert(rng.Below(n + 1), bytes);
      }
      break;
    }
    default: {  // a run of one byte value over a short range
      const size_t at = pos();
      const uint8_t v = rng.Below(2) == 0 ? 0x00 : 0xff;
      const size_t end = std::min(n, at + 1 + rng.Below(16));
      for (size_t i = at; i < end; ++i) data[i] = v;
      break;
    }
  }
  if (data.size() > max_len_) data.resize(max_len_);
}

std::vector<uint8_t> Mutator::Mutate(size_t index, uint64_t step) const {
  SplitMix64 rng(seed_ ^ (0x9e3779b97f4a7c15ULL * (index + 1)) ^ (step * 0xd1b54a32d192ed03ULL));
  rng.Next();
  std::vector<uint8_t> data = corpus_[index];
  const size_t edits = 1 + rng.Below(4);
  for (size_t i = 0; i < edits; ++i) EditOnce(data, rng);
  return data;
}

}  // namespace evermap::fuzz
