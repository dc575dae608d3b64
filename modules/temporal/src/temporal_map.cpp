#include "evermap/temporal/temporal_map.h"

#include <cmath>
#include <numbers>

#include "evermap/core/atomic_file.h"
#include "evermap/core/container.h"
#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/options.h"
#include "evermap/temporal/spectral_octree.h"

namespace evermap::temporal {

namespace {
constexpr FourCC kKind("EVTM");
constexpr uint32_t kVersion = 1;
constexpr FourCC kOptsTag("OPTS");
constexpr FourCC kPlaceTag("PLAC");
}  // namespace

struct PlaceMapCodec {
  static void Write(ByteWriter& w, const PlaceMap& m) {
    w.String(m.def_.name);
    WritePose2D(w, m.def_.pose);
    w.VarU64(m.stats_.frames);
    w.VarU64(m.stats_.registered);
    w.VarU64(m.stats_.samples);
    w.VarU64(m.stats_.occupied_samples);
    w.I64(m.stats_.first);
    w.I64(m.stats_.last);
    w.VarU64(m.reference_.size());
    for (const Eigen::Vector3f& p : m.reference_) {
      w.F32(p.x());
      w.F32(p.y());
      w.F32(p.z());
    }
    const std::vector<uint64_t> keys = m.CellKeys();
    w.VarU64(keys.size());
    uint64_t prev = 0;
    for (size_t i = 0; i < keys.size(); ++i) {
      w.VarU64(i == 0 ? keys[i] : keys[i] - prev);
      prev = keys[i];
    }
    m.cells_.Serialize(w);
  }

  static PlaceMap Read(ByteReader& r, const OctreeOptions& o) {
    PlaceDef def;
    def.name = r.String(256);
    if (def.name.empty()) r.Fail("empty place name");
    def.pose = ReadPose2D(r, "place pose");
    PlaceMap m(def, o.resolution_m);
    m.max_order_ = o.max_order;
    m.stats_.frames = r.VarU64();
    m.stats_.registered = r.VarU64();
    m.stats_.samples = r.VarU64();
    m.stats_.occupied_samples = r.VarU64();
    m.stats_.first = r.I64();
    m.stats_.last = r.I64();
    if (m.stats_.registered > m.stats_.frames || m.stats_.occupied_samples > m.stats_.samples ||
        m.stats_.first > m.stats_.last) {
      r.Fail("inconsistent place statistics");
    }
    const uint64_t points = r.ReadCount(12, "reference points");
    m.reference_.reserve(points);
    for (uint64_t i = 0; i < points; ++i) {
      Eigen::Vector3f p;
      p.x() = r.F32();
      p.y() = r.F32();
      p.z() = r.F32();
      if (!p.allFinite()) r.Fail("non-finite reference point");
      m.reference_.push_back(p);
    }
    const uint64_t n = r.ReadCount(1, "cells");
    if (n > 0x7FFFFFFFu) r.Fail("too many cells");
    uint64_t key = 0;
    for (uint64_t i = 0; i < n; ++i) {
      const size_t at = r.offset();
      const uint64_t delta = r.VarU64();
      if (i > 0 && delta == 0) r.FailAt(at, "cell keys not strictly increasing");
      if (delta > (uint64_t{1} << 48) || key + delta >= (uint64_t{1} << 48)) r.FailAt(at, "cell key out of range");
      key += delta;
      m.tree_->Touch(UnpackKey(key))->set_cell(static_cast<uint32_t>(i));
    }
    m.cells_ = spectral::SpectralArray::Deserialize(r);
    if (m.cells_.size() != n) r.Fail("spectral array has " + std::to_string(m.cells_.size()) +
                                     " states for " + std::to_string(n) + " cells");
    return m;
  }
};

const PlaceMap* TemporalMap::Find(const std::string& name) const {
  for (const PlaceMap& p : places) {
    if (p.name() == name) return &p;
  }
  return nullptr;
}

std::vector<uint8_t> SerializeTemporalMap(const TemporalMap& map) {
  ContainerWriter out(kKind, kVersion);
  ByteWriter w;
  const OctreeOptions& o = map.octree;
  w.F64(o.resolution_m);
  w.F64(o.max_range_m);
  w.F64(o.min_range_m);
  w.VarU64(static_cast<uint64_t>(o.range_image_decimation));
  w.VarU64(static_cast<uint64_t>(o.max_order));
  spectral::WriteCandidateOptions(w, o.Spectral());
  w.F64(o.min_span_periods);
  out.Add(kOptsTag, std::move(w));
  for (const PlaceMap& p : map.places) {
    ByteWriter pw;
    PlaceMapCodec::Write(pw, p);
    out.Add(kPlaceTag, std::move(pw));
  }
  return out.Serialize();
}

void SaveTemporalMap(const TemporalMap& map, const std::string& path) {
  WriteFileAtomically(path, SerializeTemporalMap(map));
}

TemporalMap ParseTemporalMap(std::vector<uint8_t> bytes, const std::string& source) {
  const Container c = Container::Parse(std::move(bytes), source, kKind, kVersion);
  TemporalMap map;
  {
    ByteReader r = c.Reader(kOptsTag);
    OctreeOptions& o = map.octree;
    o.resolution_m = r.F64();
    o.max_range_m = r.F64();
    o.min_range_m = r.F64();
    const uint64_t dec = r.VarU64();
    const uint64_t order = r.VarU64();
    if (dec > 64 || order > 16) r.Fail("decimation or order out of range");
    o.range_image_decimation = static_cast<int>(dec);
    o.max_order = static_cast<int>(order);
    spectral::NonUniformOptions so;
    spectral::ReadCandidateOptions(r, "candidate options", so);
    if (!so.extra_periods_s.empty()) r.Fail("extra periods are not used by temporal maps");
    o.base_period_s = so.base_period_s;
    o.harmonics = so.harmonics;
    o.min_span_periods = r.F64();
    r.ExpectEnd();
    if (auto error = o.Validate()) r.Fail("invalid options: " + *error);
  }
  for (const ContainerChunk& chunk : c.Chunks(kPlaceTag)) {
    ByteReader r = c.Reader(chunk);
    PlaceMap p = PlaceMapCodec::Read(r, map.octree);
    r.ExpectEnd();
    if (map.Find(p.name())) r.Fail("duplicate place \"" + p.name() + "\"");
    map.places.push_back(std::move(p));
  }
  return map;
}

TemporalMap LoadTemporalMap(const std::string& path) {
  return ParseTemporalMap(ReadFileBytes(path, Container::kDefaultMaxFileBytes), path);
}

std::vector<PlaceDef> LoadPlaces(const config::IniFile& ini) {
  std::vector<PlaceDef> places;
  for (const std::string& name : ini.SectionNames()) {
    if (name.empty()) throw ConfigError(ini.source() + ": keys outside a [place] section");
    const config::IniSection s = ini.Section(name);
    PlaceDef p;
    p.name = name;
    p.pose.x = s.GetDouble("x_m", config::Range::Any());
    p.pose.y = s.GetDouble("y_m", config::Range::Any());
    p.pose.yaw = s.GetAngleDeg("yaw_deg", config::Range::Closed(-360, 360));
    places.push_back(p);
  }
  ini.ExpectAllConsumed();
  if (places.empty()) throw ConfigError(ini.source() + ": no places (one section per place)");
  return places;
}

}  // namespace evermap::temporal
