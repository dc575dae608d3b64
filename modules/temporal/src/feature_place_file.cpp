#include "evermap/temporal/feature_place_file.h"

#include <bit>
#include <cmath>
#include <limits>

#include "evermap/core/atomic_file.h"
#include "evermap/core/container.h"
#include "evermap/core/error.h"
#include "evermap/core/pose2d.h"
#include "evermap/temporal/frame.h"

namespace evermap::temporal {

namespace {
constexpr FourCC kKind("EVPL");
constexpr FourCC kOptsTag("OPTS");
constexpr FourCC kPlaceTag("PLAC");
constexpr FourCC kImageTag("IMAG");
constexpr uint64_t kMaxDescriptorBytes = 256;

void WriteOptions(ByteWriter& w, const FeaturePlaceOptions& o) {
  w.VarU64(static_cast<uint64_t>(o.max_order));
  spectral::WriteCandidateOptions(w, o.Spectral());
  w.F64(o.min_span_periods);
  w.Bool(o.absent_before_joining);
  w.VarU64(static_cast<uint64_t>(o.max_features));
  w.F64(o.prune_single_after_days);
  w.VarU64(static_cast<uint64_t>(o.merge_hamming));
  w.F64(o.merge_angle_rad);
}

FeaturePlaceOptions ReadModelOptions(ByteReader& r) {
  FeaturePlaceOptions o;
  const uint64_t order = r.VarU64();
  if (order > 16) r.Fail("max_order " + std::to_string(order) + " out of range");
  o.max_order = static_cast<int>(order);
  spectral::NonUniformOptions so;
  spectral::ReadCandidateOptions(r, "candidate options", so);
  if (!so.extra_periods_s.empty()) r.Fail("extra periods are not used by feature places");
  o.base_period_s = so.base_period_s;
  o.harmonics = so.harmonics;
  o.min_span_periods = r.F64();
  o.absent_before_joining = r.Bool();
  const uint64_t max_features = r.VarU64();
  if (max_features > 1000000) r.Fail("max_features out of range");
  o.max_features = static_cast<int>(max_features);
  o.prune_single_after_days = r.F64();
  const uint64_t merge = r.VarU64();
  if (merge > 256) r.Fail("merge_hamming out of range");
  o.merge_hamming = static_cast<int>(merge);
  o.merge_angle_rad = r.F64();
  r.ExpectEnd();
  if (auto error = o.Validate()) r.Fail("invalid options: " + *error);
  return o;
}

}  // namespace

struct FeaturePlaceCodec {
  static void Write(ByteWriter& w, const FeaturePlace& p) {
    w.String(p.def_.name);
    WritePose2D(w, p.def_.pose);
    const size_t e = p.times_.size();
    w.VarU64(e);
    for (size_t i = 0; i < e; ++i) {
      if (i == 0) {
        w.I64(p.times_[0]);
      } else {
        w.VarU64(static_cast<uint64_t>(p.times_[i] - p.times_[i - 1]));
      }
    }
    const size_t n = p.tracks_.size();
    w.VarU64(n);
    w.VarU64(static_cast<uint64_t>(p.descriptors_.dims()));
    for (size_t j = 0; j < n; ++j) {
      const FeaturePlace::Track& t = p.tracks_[j];
      for (int k = 0; k < 3; ++k) w.F64(p.bearings_[j][k]);
      w.F64(p.pixels_[j].u);
      w.F64(p.pixels_[j].v);
      w.VarU64(t.joined);
      const size_t bits = e - t.joined;
      for (size_t b = 0; b < (bits + 7) / 8; ++b) w.U8(static_cast<uint8_t>(t.bits[b / 8] >> (8 * (b % 8))));
    }
    w.Bytes(p.descriptors_.binary_data());
    w.Bool(p.fitted());
    for (const spectral::SpectralArray& a : p.models_) a.Serialize(w);
  }

  static FeaturePlace Read(ByteReader& r, const FeaturePlaceOptions& o) {
    PlaceDef def;
    def.name = r.String(256);
    if (def.name.empty()) r.Fail("empty place name");
    def.pose = ReadPose2D(r, "place pose");
    FeaturePlace p(def);
    const uint64_t e = r.ReadCount(1, "observations");
    if (e >= 0xFFFFFFF0u) r.Fail("too many observations");
    p.times_.reserve(e);
    for (uint64_t i = 0; i < e; ++i) {
      if (i == 0) {
        p.times_.push_back(r.I64());
        continue;
      }
      const size_t at = r.offset();
      const uint64_t delta = r.VarU64();
      if (delta == 0 || delta > (uint64_t{1} << 62) ||
          p.times_.back() > std::numeric_limits<int64_t>::max() - static_cast<int64_t>(delta)) {
        r.FailAt(at, "observation times not strictly increasing or out of range");
      }
      p.times_.push_back(p.times_.back() + static_cast<int64_t>(delta));
    }
    const uint64_t n = r.ReadCount(42, "features");
    if (n > static_cast<uint64_t>(o.max_features)) {
      r.Fail(std::to_string(n) + " features: more than max_features = " + std::to_string(o.max_features));
    }
    const uint64_t dims = r.VarU64();
    if (dims == 0 || dims > kMaxDescriptorBytes) r.Fail("descriptor length " + std::to_string(dims) + " out of range");
    if (n > 0 && e == 0) r.Fail("features without observations");
    p.descriptors_ = vision::DescriptorMatrix(vision::DescriptorKind::kBinary, static_cast<int>(dims));
    p.tracks_.resize(n);
    p.bearings_.resize(n);
    p.pixels_.resize(n);
    for (uint64_t j = 0; j < n; ++j) {
      const size_t at = r.offset();
      Eigen::Vector3d b;
      for (int k = 0; k < 3; ++k) b[k] = r.F64();
      if (!b.allFinite() || std::abs(b.norm() - 1.0) > 1e-6) r.FailAt(at, "feature bearing is not a unit vector");
      p.bearings_[j] = b;
      p.pixels_[j].u = r.F64();
      p.pixels_[j].v = r.F64();
      if (!std::isfinite(p.pixels_[j].u) || !std::isfinite(p.pixels_[j].v)) r.FailAt(at, "non-finite feature pixel");
      FeaturePlace::Track& t = p.tracks_[j];
      const size_t joined_at = r.offset();
      const uint64_t joined = r.VarU64();
      if (joined >= e) r.FailAt(joined_at, "feature joined at observation " + std::to_string(joined) + " of " + std::to_string(e));
      t.joined = static_cast<uint32_t>(joined);
      const uint64_t bits = e - joined;
      const std::span<const uint8_t> bytes = r.Bytes((bits + 7) / 8);
      t.bits.assign((bits + 63) / 64, 0);
      for (size_t b = 0; b < bytes.size(); ++b) t.bits[b / 8] |= uint64_t{bytes[b]} << (8 * (b % 8));
      if (bits % 8 != 0 && (bytes.back() >> (bits % 8)) != 0) r.Fail("visibility bits beyond the last observation");
      if ((t.bits[0] & 1u) == 0) r.Fail("feature not seen at the observation it joined");
      for (size_t w = 0; w < t.bits.size(); ++w) {
        t.seen += static_cast<uint32_t>(std::popcount(t.bits[w]));
        if (t.bits[w]) t.last_seen = t.joined + static_cast<uint32_t>(64 * w + 63 - std::countl_zero(t.bits[w]));
      }
    }
    const std::span<const uint8_t> rows = r.Bytes(n * dims);
    p.descriptors_.Reserve(n);
    for (uint64_t j = 0; j < n; ++j) p.descriptors_.AppendBinary(rows.subspan(j * dims, dims));
    if (r.Bool()) {
      const spectral::NonUniformOptions so = o.Spectral();
      for (int k = 0; k <= o.max_order; ++k) {
        const size_t at = r.offset();
        spectral::SpectralArray a = spectral::SpectralArray::Deserialize(r);
        const spectral::CandidateSet& c = a.candidates();
        if (a.size() != n) {
          r.FailAt(at, "order-" + std::to_string(k) + " model has " + std::to_string(a.size()) + " states for " +
                           std::to_string(n) + " features");
        }
        if (c.base_period_s() != so.base_period_s || c.harmonics() != so.harmonics ||
            c.size() != static_cast<size_t>(so.harmonics)) {
          r.FailAt(at, "order-" + std::to_string(k) + " model: candidates differ from the options");
        }
        if (n > 0 && a.t0_s() != ToUnixSeconds(p.times_.front())) {
          r.FailAt(at, "order-" + std::to_string(k) + " model: t0 is not the first observation");
        }
        if (a.component_count() > static_cast<size_t>(k) * a.dynamic_count()) {
          r.FailAt(at, "order-" + std::to_string(k) + " model has states with more than " + std::to_string(k) +
                           " components");
        }
        p.models_.push_back(std::move(a));
      }
    }
    return p;
  }
};

struct FeaturePlaceMapCodec {
  static FeaturePlaceMap Make(const FeaturePlaceOptions& o) {
    FeaturePlaceConfig c;
    c.model = o;
    return FeaturePlaceMap(c);
  }
  static void Add(FeaturePlaceMap& m, FeaturePlace p) { m.places_.push_back(std::move(p)); }
};

namespace {

ContainerWriter MapWriter(const FeaturePlaceMap& map) {
  ContainerWriter out(kKind, kFeaturePlaceFileVersion);
  ByteWriter w;
  WriteOptions(w, map.config().model);
  out.Add(kOptsTag, std::move(w));
  for (const FeaturePlace& p : map.places()) {
    if (p.fitted() && p.max_order() != map.config().model.max_order) {
      throw UsageError("place \"" + p.name() + "\" was fitted with another max_order than the map's options");
    }
    ByteWriter pw;
    FeaturePlaceCodec::Write(pw, p);
    out.Add(kPlaceTag, std::move(pw));
  }
  return out;
}

}  // namespace

std::vector<uint8_t> SerializeFeaturePlaceMap(const FeaturePlaceMap& map) { return MapWriter(map).Serialize(); }

std::vector<uint8_t> SerializeFeaturePlaceFile(const FeaturePlaceMap& map, const std::vector<PlaceImage>& images) {
  ContainerWriter out = MapWriter(map);
  std::vector<uint8_t> has_image(map.size(), 0);
  for (const PlaceImage& image : images) {
    const int place = map.IndexOf(image.place);
    if (place < 0) throw UsageError("image of \"" + image.place + "\": no such place in the map");
    if (has_image[static_cast<size_t>(place)]++) throw UsageError("second image of place \"" + image.place + "\"");
    if (auto e = image.Check()) throw UsageError(*e);
    ByteWriter w;
    WritePlaceImage(w, image);
    out.Add(kImageTag, std::move(w));
  }
  return out.Serialize();
}

void SaveFeaturePlaceFile(const FeaturePlaceMap& map, const std::vector<PlaceImage>& images,
                          const std::string& path) {
  WriteFileAtomically(path, SerializeFeaturePlaceFile(map, images));
}

const PlaceImage* FeaturePlaceFile::ImageOf(const std::string& name) const {
  for (const PlaceImage& image : images) {
    if (image.place == name) return &image;
  }
  return nullptr;
}

void SaveFeaturePlaceMap(const FeaturePlaceMap& map, const std::string& path) {
  WriteFileAtomically(path, SerializeFeaturePlaceMap(map));
}

namespace {

FeaturePlaceMap ReadMap(const Container& c) {
  ByteReader opts = c.Reader(kOptsTag);
  const FeaturePlaceOptions o = ReadModelOptions(opts);
  FeaturePlaceMap map = FeaturePlaceMapCodec::Make(o);
  for (const ContainerChunk& chunk : c.Chunks(kPlaceTag)) {
    ByteReader r = c.Reader(chunk);
    FeaturePlace p = FeaturePlaceCodec::Read(r, o);
    r.ExpectEnd();
    if (map.IndexOf(p.name()) >= 0) r.Fail("duplicate place \"" + p.name() + "\"");
    FeaturePlaceMapCodec::Add(map, std::move(p));
  }
  return map;
}

}  // namespace

FeaturePlaceMap ParseFeaturePlaceMap(std::vector<uint8_t> bytes, const std::string& source) {
  const Container c = Container::Parse(std::move(bytes), source, kKind, kFeaturePlaceFileVersion);
  return ReadMap(c);
}

FeaturePlaceFile ParseFeaturePlaceFile(std::vector<uint8_t> bytes, const std::string& source) {
  const Container c = Container::Parse(std::move(bytes), source, kKind, kFeaturePlaceFileVersion);
  FeaturePlaceFile file{ReadMap(c), {}};
  for (const ContainerChunk& chunk : c.Chunks(kImageTag)) {
    ByteReader r = c.Reader(chunk);
    PlaceImage image = ReadPlaceImage(r);
    r.ExpectEnd();
    if (file.map.IndexOf(image.place) < 0) r.Fail("image of \"" + image.place + "\": no such place in the file");
    if (file.ImageOf(image.place) != nullptr) r.Fail("second image of place \"" + image.place + "\"");
    file.images.push_back(std::move(image));
  }
  return file;
}

FeaturePlaceFile LoadFeaturePlaceFile(const std::string& path) {
  return ParseFeaturePlaceFile(ReadFileBytes(path, Container::kDefaultMaxFileBytes), path);
}

FeaturePlaceMap LoadFeaturePlaceMap(const std::string& path) {
  return ParseFeaturePlaceMap(ReadFileBytes(path, Container::kDefaultMaxFileBytes), path);
}

}  // namespace evermap::temporal
