#include "node_codec.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <thread>
#include <limits>

#include "evermap/core/error.h"
#include "evermap/map/day_runs.h"
#include "evermap/memory/feature_memory.h"
#include "evermap/vision/spherical_view.h"

namespace evermap::map::internal {
namespace {

constexpr uint64_t kMaxNodeId = std::numeric_limits<NodeId>::max();
constexpr uint64_t kMaxTeachSourceBytes = 1 << 20;

NodeId ReadNodeId(ByteReader& in, const char* what) {
  const size_t at = in.offset();
  const uint64_t id = in.VarU64();
  if (id > kMaxNodeId) in.FailAt(at, std::string(what) + " " + std::to_string(id) + " does not fit 32 bits");
  return static_cast<NodeId>(id);
}

uint32_t ReadU32Count(ByteReader& in, const char* what) {
  const size_t at = in.offset();
  const uint64_t v = in.VarU64();
  if (v > std::numeric_limits<uint32_t>::max()) {
    in.FailAt(at, std::string(what) + " " + std::to_string(v) + " does not fit 32 bits");
  }
  return static_cast<uint32_t>(v);
}

double ReadFinite(ByteReader& in, const char* what) {
  const size_t at = in.offset();
  const double v = in.F64();
  if (!std::isfinite(v)) in.FailAt(at, std::string(what) + " is not finite");
  return v;
}

void EncodeDay(const DayRecord& d, ByteWriter& out) {
  out.VarI64(d.day);
  out.I64(d.view_time);
  out.VarU64(d.static_matches);
  out.VarU64(d.adaptive_matches);
  out.F64(d.yaw_rad);
  out.VarU64(d.added);
  out.VarU64(d.promoted);
  out.VarU64(d.forgotten);
  out.VarU64(d.ltm_size);
  out.VarU64(d.stm_size);
}

DayRecord DecodeDay(ByteReader& in) {
  DayRecord d;
  d.day = in.VarI64();
  d.view_time = in.I64();
  d.static_matches = ReadU32Count(in, "static matches");
  d.adaptive_matches = ReadU32Count(in, "adaptive matches");
  d.yaw_rad = ReadFinite(in, "day yaw");
  d.added = ReadU32Count(in, "added count");
  d.promoted = ReadU32Count(in, "promoted count");
  d.forgotten = ReadU32Count(in, "forgotten count");
  d.ltm_size = ReadU32Count(in, "LTM size");
  d.stm_size = ReadU32Count(in, "STM size");
  return d;
}

// Folded days (NODE v2): VarU64 count; when > 0, VarI64 first day, VarU64
// last - first, VarU64 sums of static / adaptive matches, added, promoted,
// forgotten.
void EncodeFolded(const FoldedDays& f, ByteWriter& out) {
  out.VarU64(f.days);
  if (f.days == 0) return;
  out.VarI64(f.first_day);
  out.VarU64(static_cast<uint64_t>(f.last_day) - static_cast<uint64_t>(f.first_day));
  for (uint64_t v : {f.static_matches, f.adaptive_matches, f.added, f.promoted, f.forgotten}) out.VarU64(v);
}

FoldedDays DecodeFolded(ByteReader& in, const std::vector<DayRecord>& kept) {
  FoldedDays f;
  const size_t at = in.offset();
  f.days = in.VarU64();
  if (f.days == 0) return f;
  f.first_day = in.VarI64();
  const uint64_t span = in.VarU64();
  if (span > static_cast<uint64_t>(std::numeric_limits<int64_t>::max() - std::max<int64_t>(f.first_day, 0)) ||
      f.days - 1 > span) {
    in.FailAt(at, std::to_string(f.days) + " folded day records cannot span " + std::to_string(span) + " days");
  }
  f.last_day = f.first_day + static_cast<int64_t>(span);
  if (!kept.empty() && f.last_day >= kept.front().day) {
    in.FailAt(at, "folded days end on day " + std::to_string(f.last_day) + ", not before the first day record " +
                      std::to_string(kept.front().day));
  }
  for (uint64_t* v : {&f.static_matches, &f.adaptive_matches, &f.added, &f.promoted, &f.forgotten}) *v = in.VarU64();
  return f;
}

// DAYS v1: VarU64 count + VarI64 days, strictly ascending.
std::vector<int64_t> ReadDayList(ByteReader& in) {
  const uint64_t n = in.ReadCount(1, "applied days");
  std::vector<int64_t> days;
  days.reserve(n);
  for (uint64_t i = 0; i < n; ++i) {
    const size_t at = in.offset();
    days.push_back(in.VarI64());
    if (i > 0 && days[i - 1] >= days[i]) in.FailAt(at, "applied days are not strictly ascending");
  }
  return days;
}

// DAYS v2: runs ascending with at least one day between them, at most
// kMaxAppliedDays days in all (a run's length is read from disk).
std::vector<int64_t> ReadDayRuns(ByteReader& in) {
  const uint64_t n = in.ReadCount(2, "applied day runs");
  std::vector<DayRun> runs;
  runs.reserve(n);
  uint64_t total = 0;
  for (uint64_t i = 0; i < n; ++i) {
    const size_t at = in.offset();
    DayRun r;
    r.first = in.VarI64();
    const uint64_t span = in.VarU64();
    if (span >= kMaxAppliedDays || total + span + 1 > kMaxAppliedDays) {
      in.FailAt(at, "more than " + std::to_string(kMaxAppliedDays) + " applied days");
    }
    if (r.first > std::numeric_limits<int64_t>::max() - static_cast<int64_t>(span)) {
      in.FailAt(at, "applied day run overflows");
    }
    r.last = r.first + static_cast<int64_t>(span);
    if (!runs.empty() && (r.first <= runs.back().last || r.first - 1 == runs.back().last)) {
      in.FailAt(at, "applied day runs are not ascending with gaps between them");
    }
    total += span + 1;
    runs.push_back(r);
  }
  return FromDayRuns(runs);
}

}  // namespace

void EncodeNode(const MapNode& node, ByteWriter& out) {
  out.VarU64(node.id);
  out.I64(node.created);
  vision::EncodeView(node.static_view, out);
  const AdaptiveView& a = node.adaptive;
  memory::EncodeMemory(a.memory(), out);
  out.VarU64(a.ids().size());
  memory::FeatureId previous = 0;
  for (memory::FeatureId id : a.ids()) {
    out.VarU64(id - previous);  // ids ascend strictly: deltas are small
    previous = id;
  }
  vision::EncodeView(a.features(), out);
  out.VarU64(a.next_id());
  out.VarU64(node.days.size());
  for (const DayRecord& d : node.days) EncodeDay(d, out);
  EncodeFolded(node.folded, out);
}

MapNode DecodeNode(ByteReader& in, uint32_t version) {
  MapNode node;
  node.id = ReadNodeId(in, "node id");
  node.created = in.I64();
  node.static_view = vision::DecodeView(in);
  memory::FeatureMemory memory = memory::DecodeMemory(in);
  const uint64_t id_count = in.ReadCount(1, "feature ids");
  std::vector<memory::FeatureId> ids;
  ids.reserve(id_count);
  memory::FeatureId id = 0;
  for (uint64_t i = 0; i < id_count; ++i) {
    const size_t at = in.offset();
    const uint64_t delta = in.VarU64();
    if (i > 0 && delta == 0) in.FailAt(at, "feature ids are not strictly ascending");
    if (delta > std::numeric_limits<memory::FeatureId>::max() - id) in.FailAt(at, "feature id overflows");
    id += delta;
    ids.push_back(id);
  }
  vision::SphericalView features = vision::DecodeView(in);
  const memory::FeatureId next_id = in.VarU64();
  const size_t parts_end = in.offset();
  try {
    node.adaptive = AdaptiveView::FromParts(std::move(memory), std::move(ids), std::move(features), next_id);
  } catch (const DataError& e) {
    in.FailAt(parts_end, std::string("node ") + std::to_string(node.id) + ": " + e.what());
  }
  const uint64_t day_count = in.ReadCount(24, "day records");
  node.days.reserve(day_count);
  for (uint64_t i = 0; i < day_count; ++i) node.days.push_back(DecodeDay(in));
  if (version >= 2) node.folded = DecodeFolded(in, node.days);
  return node;
}

namespace {

// Runs body(begin, end) over [0, n) split into contiguous ranges, one per
// worker (at most 4, fewer for small n); rethrows the exception of the
// lowest range that failed, so errors are reported as a serial loop would.
template <class Body>
void ParallelRanges(size_t n, const Body& body) {
  const size_t hw = std::max(1u, std::thread::hardware_concurrency());
  const size_t workers = std::min<size_t>({hw, 4, (n + 63) / 64});
  if (workers <= 1) {
    body(size_t{0}, n);
    return;
  }
  std::vector<std::exception_ptr> errors(workers);
  std::vector<std::thread> threads;
  auto run = [&](size_t w) {
    try {
      body(n * w / workers, n * (w + 1) / workers);
    } catch (...) {
      errors[w] = std::current_exception();
    }
  };
  for (size_t w = 1; w < workers; ++w) threads.emplace_back(run, w);
  run(0);
  for (std::thread& t : threads) t.join();
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

}  // namespace

ContainerWriter EncodeNodes(const HybridMap& map) {
  std::vector<const MapNode*> nodes;
  nodes.reserve(map.nodes.size());
  for (const auto& [id, node] : map.nodes) nodes.push_back(&node);
  std::vector<std::vector<uint8_t>> payloads(nodes.size());
  ParallelRanges(nodes.size(), [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      const MapNode& node = *nodes[i];
      // Reserve roughly what two views of ORB features take, to avoid regrowth.
      ByteWriter out(64 + 72 * (node.static_view.size() + node.adaptive.features().size()) +
                     12 * node.adaptive.ids().size() + 64 * node.days.size());
      EncodeNode(node, out);
      payloads[i] = out.Take();
    }
  });
  ContainerWriter writer(kNodesKind, kNodesVersion);
  for (std::vector<uint8_t>& payload : payloads) writer.Add(kNodeTag, std::move(payload));
  return writer;
}

void DecodeNodes(const Container& container, HybridMap& map) {
  const std::vector<ContainerChunk>& chunks = container.chunks();
  for (const ContainerChunk& chunk : chunks) {
    if (chunk.tag != kNodeTag) {
      throw DataError(container.Describe(chunk) + ": unexpected chunk (expected " +
                      kNodeTag.Quoted() + ")");
    }
  }
  // Nodes decode independently (the expensive part: views and bearings).
  std::vector<MapNode> decoded(chunks.size());
  ParallelRanges(chunks.size(), [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      ByteReader in = container.Reader(chunks[i]);
      decoded[i] = DecodeNode(in, container.version());
      in.ExpectEnd();
    }
  });
  for (size_t i = 0; i < chunks.size(); ++i) {
    const NodeId id = decoded[i].id;
    if (!map.nodes.emplace(id, std::move(decoded[i])).second) {
      throw DataError(container.Describe(chunks[i]) + ": node " + std::to_string(id) + " repeated");
    }
  }
}

ContainerWriter EncodeMapInfo(const HybridMap& map) {
  ContainerWriter writer(kMapKind, kMapVersion);
  {
    ByteWriter out;
    out.VarU64(static_cast<uint64_t>(map.memory_options.stm_stages));
    out.VarU64(static_cast<uint64_t>(map.memory_options.ltm_stages));
    writer.Add("MOPT", std::move(out));
  }
  {
    // v2: VarU64 run count, per run VarI64 first day, VarU64 last - first.
    ByteWriter out;
    const std::vector<DayRun> runs = ToDayRuns(map.applied_days);
    out.VarU64(runs.size());
    for (const DayRun& r : runs) {
      out.VarI64(r.first);
      out.VarU64(static_cast<uint64_t>(r.last) - static_cast<uint64_t>(r.first));
    }
    writer.Add("DAYS", std::move(out));
  }
  {
    ByteWriter out;
    out.String(map.teach_source);
    out.I64(map.created);
    writer.Add("META", std::move(out));
  }
  {
    ByteWriter out(16 + 30 * map.graph.poses.size());
    out.VarU64(map.graph.root);
    out.VarU64(map.graph.poses.size());
    for (const auto& [id, pose] : map.graph.poses) {
      out.VarU64(id);
      WritePose2D(out, pose);
    }
    writer.Add("POSE", std::move(out));
  }
  {
    ByteWriter out(16 + 110 * map.graph.edges.size());
    out.VarU64(map.graph.edges.size());
    for (const GraphEdge& e : map.graph.edges) {
      out.VarU64(e.from);
      out.VarU64(e.to);
      out.U8(static_cast<uint8_t>(e.kind));
      WritePose2D(out, e.measurement);
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) out.F64(e.information(r, c));
      }
    }
    writer.Add("EDGE", std::move(out));
  }
  return writer;
}

void DecodeMapInfo(const Container& container, HybridMap& map) {
  {
    ByteReader in = container.Reader("MOPT");
    const size_t at = in.offset();
    const uint64_t stm = in.VarU64();
    const uint64_t ltm = in.VarU64();
    if (stm < 1 || stm > memory::kMaxStages || ltm < 1 || ltm > memory::kMaxStages) {
      in.FailAt(at, "memory stages " + std::to_string(stm) + "/" + std::to_string(ltm) +
                        " outside [1, " + std::to_string(memory::kMaxStages) + "]");
    }
    map.memory_options.stm_stages = static_cast<int>(stm);
    map.memory_options.ltm_stages = static_cast<int>(ltm);
    in.ExpectEnd();
  }
  {
    ByteReader in = container.Reader("DAYS");
    map.applied_days = container.version() >= 2 ? ReadDayRuns(in) : ReadDayList(in);
    in.ExpectEnd();
  }
  {
    ByteReader in = container.Reader("META");
    map.teach_source = in.String(kMaxTeachSourceBytes);
    map.created = in.I64();
    in.ExpectEnd();
  }
  {
    ByteReader in = container.Reader("POSE");
    map.graph.root = ReadNodeId(in, "root id");
    const uint64_t n = in.ReadCount(25, "poses");
    for (uint64_t i = 0; i < n; ++i) {
      const size_t at = in.offset();
      const NodeId id = ReadNodeId(in, "node id");
      const Pose2D pose = ReadPose2D(in, "pose");
      if (!map.graph.poses.emplace(id, pose).second) {
        in.FailAt(at, "pose of node " + std::to_string(id) + " repeated");
      }
    }
    in.ExpectEnd();
  }
  {
    ByteReader in = container.Reader("EDGE");
    const uint64_t n = in.ReadCount(99, "edges");
    map.graph.edges.reserve(n);
    for (uint64_t i = 0; i < n; ++i) {
      GraphEdge e;
      e.from = ReadNodeId(in, "edge source");
      e.to = ReadNodeId(in, "edge target");
      const size_t kind_at = in.offset();
      const uint8_t kind = in.U8();
      if (kind > static_cast<uint8_t>(EdgeKind::kVisual)) {
        in.FailAt(kind_at, "unknown edge kind " + std::to_string(kind));
      }
      e.kind = static_cast<EdgeKind>(kind);
      e.measurement = ReadPose2D(in, "pose");
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) e.information(r, c) = ReadFinite(in, "information entry");
      }
      map.graph.edges.push_back(e);
    }
    in.ExpectEnd();
  }
}

}  // namespace evermap::map::internal
