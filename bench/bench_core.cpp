// Throughput of evermap's storage primitives: CRC-32, the container
// (serialize and parse a 64 MiB payload in 16 chunks) and varint coding.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "evermap/core/byte_io.h"
#include "evermap/core/container.h"
#include "evermap/core/crc32.h"

namespace {

constexpr size_t kPayloadBytes = size_t{64} << 20;
constexpr size_t kChunks = 16;
constexpr size_t kVarints = 1'000'000;

std::vector<uint8_t> RandomBytes(size_t n) {
  std::vector<uint8_t> out(n);
  std::mt19937_64 rng(1);
  for (size_t i = 0; i + 8 <= n; i += 8) {
    const uint64_t v = rng();
    for (size_t k = 0; k < 8; ++k) out[i + k] = static_cast<uint8_t>(v >> (8 * k));
  }
  return out;
}

// Values spread over all varint lengths (1 to 10 bytes), small ones likelier.
std::vector<uint64_t> VarintValues() {
  std::vector<uint64_t> values(kVarints);
  std::mt19937_64 rng(2);
  for (auto& v : values) v = rng() >> (rng() % 64);
  return values;
}

evermap::ContainerWriter MakeWriter(const std::vector<uint8_t>& payload) {
  evermap::ContainerWriter writer("BNCH", 1);
  const size_t per_chunk = payload.size() / kChunks;
  for (size_t i = 0; i < kChunks; ++i) {
    writer.Add("DATA", std::span<const uint8_t>(payload.data() + i * per_chunk, per_chunk));
  }
  return writer;
}

void BM_Crc32_64MiB(benchmark::State& state) {
  const auto data = RandomBytes(kPayloadBytes);
  for (auto _ : state) {
    uint32_t crc = evermap::Crc32(data);
    benchmark::DoNotOptimize(crc);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * data.size()));
}
BENCHMARK(BM_Crc32_64MiB)->Unit(benchmark::kMillisecond);

void BM_ContainerSerialize_64MiB_16Chunks(benchmark::State& state) {
  const auto payload = RandomBytes(kPayloadBytes);
  const evermap::ContainerWriter writer = MakeWriter(payload);
  for (auto _ : state) {
    std::vector<uint8_t> bytes = writer.Serialize();
    benchmark::DoNotOptimize(bytes.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * payload.size()));
}
BENCHMARK(BM_ContainerSerialize_64MiB_16Chunks)->Unit(benchmark::kMillisecond);

// The same into a reused buffer: the CPU cost without a fresh 64 MiB
// allocation's page faults (which dominate the fresh case on some VMs).
void BM_ContainerSerializeReused_64MiB_16Chunks(benchmark::State& state) {
  const auto payload = RandomBytes(kPayloadBytes);
  const evermap::ContainerWriter writer = MakeWriter(payload);
  std::vector<uint8_t> bytes;
  writer.SerializeTo(bytes);
  for (auto _ : state) {
    writer.SerializeTo(bytes);
    benchmark::DoNotOptimize(bytes.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * payload.size()));
}
BENCHMARK(BM_ContainerSerializeReused_64MiB_16Chunks)->Unit(benchmark::kMillisecond);

// Parse from a span: one copy of the input plus CRC validation.
void BM_ContainerParseSpan_64MiB_16Chunks(benchmark::State& state) {
  const auto bytes = MakeWriter(RandomBytes(kPayloadBytes)).Serialize();
  for (auto _ : state) {
    const evermap::Container c =
        evermap::Container::Parse(std::span<const uint8_t>(bytes), "bench", "BNCH", 1);
    benchmark::DoNotOptimize(c.chunks().data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes.size()));
}
BENCHMARK(BM_ContainerParseSpan_64MiB_16Chunks)->Unit(benchmark::kMillisecond);

// Parse taking over a buffer (as ReadFile does): CRC validation only. The
// buffer is handed back each iteration, so no copy is timed.
void BM_ContainerParseOwned_64MiB_16Chunks(benchmark::State& state) {
  std::vector<uint8_t> bytes = MakeWriter(RandomBytes(kPayloadBytes)).Serialize();
  const size_t size = bytes.size();
  for (auto _ : state) {
    evermap::Container c = evermap::Container::Parse(std::move(bytes), "bench", "BNCH", 1);
    benchmark::DoNotOptimize(c.chunks().data());
    state.PauseTiming();
    bytes.assign(c.bytes().begin(), c.bytes().end());
    state.ResumeTiming();
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * size));
}
BENCHMARK(BM_ContainerParseOwned_64MiB_16Chunks)->Unit(benchmark::kMillisecond);

// Reference point: allocating and copying 64 MiB, what any parse of a
// borrowed span must at least do.
void BM_ReferenceFreshCopy_64MiB(benchmark::State& state) {
  const auto data = RandomBytes(kPayloadBytes);
  for (auto _ : state) {
    std::vector<uint8_t> copy(data.begin(), data.end());
    benchmark::DoNotOptimize(copy.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * data.size()));
}
BENCHMARK(BM_ReferenceFreshCopy_64MiB)->Unit(benchmark::kMillisecond);

// Steady state: the writer's memory is reused, so this times the encoder.
void BM_VarU64Encode_1M(benchmark::State& state) {
  const auto values = VarintValues();
  evermap::ByteWriter writer;
  for (const uint64_t v : values) writer.VarU64(v);
  for (auto _ : state) {
    writer.Clear();
    for (const uint64_t v : values) writer.VarU64(v);
    benchmark::DoNotOptimize(writer.bytes().data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * values.size()));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * writer.size()));
}
BENCHMARK(BM_VarU64Encode_1M)->Unit(benchmark::kMillisecond);

// A fresh writer each time: includes buffer growth and first-touch page
// faults of the ~5 MB result.
void BM_VarU64EncodeFreshWriter_1M(benchmark::State& state) {
  const auto values = VarintValues();
  size_t encoded = 0;
  for (auto _ : state) {
    evermap::ByteWriter writer;
    for (const uint64_t v : values) writer.VarU64(v);
    encoded = writer.size();
    benchmark::DoNotOptimize(writer.bytes().data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * values.size()));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * encoded));
}
BENCHMARK(BM_VarU64EncodeFreshWriter_1M)->Unit(benchmark::kMillisecond);

void BM_VarU64Decode_1M(benchmark::State& state) {
  const auto values = VarintValues();
  evermap::ByteWriter writer;
  for (const uint64_t v : values) writer.VarU64(v);
  const std::vector<uint8_t> bytes = writer.Take();
  for (auto _ : state) {
    evermap::ByteReader reader(bytes, "bench");
    uint64_t sum = 0;
    for (size_t i = 0; i < values.size(); ++i) sum += reader.VarU64();
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * values.size()));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes.size()));
}
BENCHMARK(BM_VarU64Decode_1M)->Unit(benchmark::kMillisecond);

// Mostly small values (what counts and indices usually are): 1-2 bytes.
void BM_VarU64RoundTripSmall_1M(benchmark::State& state) {
  std::vector<uint64_t> values(kVarints);
  std::mt19937_64 rng(3);
  for (auto& v : values) v = rng() % 16384;
  for (auto _ : state) {
    evermap::ByteWriter writer(values.size() * 2);
    for (const uint64_t v : values) writer.VarU64(v);
    evermap::ByteReader reader(writer.bytes(), "bench");
    uint64_t sum = 0;
    for (size_t i = 0; i < values.size(); ++i) sum += reader.VarU64();
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * values.size()));
}
BENCHMARK(BM_VarU64RoundTripSmall_1M)->Unit(benchmark::kMillisecond);

}  // namespace
