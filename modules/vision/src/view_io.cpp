// Binary encoding of SphericalView (see spherical_view.h for the layout).
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "evermap/core/container.h"
#include "evermap/core/error.h"
#include "evermap/vision/spherical_view.h"

namespace evermap::vision {

namespace {

constexpr FourCC kViewFileKind("EVSV");
constexpr FourCC kViewChunk("VIEW");
constexpr uint32_t kMaxImageSide = 1u << 16;
constexpr uint32_t kMaxDescriptorDims = 4096;
constexpr uint64_t kKeypointBytes = 8 + 8 + 4 + 4 + 4;

std::string Num(double v) { return std::to_string(v); }

}  // namespace

void EncodeView(const SphericalView& view, ByteWriter& out) {
  const EquirectCamera& c = view.camera();
  const DescriptorMatrix& d = view.descriptors();
  out.U32(static_cast<uint32_t>(c.width()));
  out.U32(static_cast<uint32_t>(c.height()));
  out.F64(c.elevation_min_rad());
  out.F64(c.elevation_max_rad());
  out.U8(static_cast<uint8_t>(view.detector()));
  out.U8(static_cast<uint8_t>(d.kind()));
  out.U32(static_cast<uint32_t>(d.dims()));
  out.VarU64(view.size());
  for (const ViewKeypoint& k : view.keypoints()) {
    out.F64(k.pixel.u);
    out.F64(k.pixel.v);
    out.F32(k.response);
    out.F32(k.size_px);
    out.I32(k.octave);
  }
  if (d.is_binary()) {
    out.Bytes(d.binary_data());
  } else {
    out.F32Array(d.float_data());
  }
}

SphericalView DecodeView(ByteReader& in) {
  const size_t start = in.offset();
  const uint32_t width = in.U32();
  const uint32_t height = in.U32();
  if (width == 0 || height == 0 || width > kMaxImageSide || height > kMaxImageSide) {
    in.FailAt(start, "camera size " + std::to_string(width) + " x " + std::to_string(height) +
                         ": expected 1 .. " + std::to_string(kMaxImageSide) + " per side");
  }
  const size_t elev_at = in.offset();
  const double elev_min = in.F64();
  const double elev_max = in.F64();
  constexpr double kHalfPi = std::numbers::pi / 2;
  if (!(elev_min >= -kHalfPi && elev_min < elev_max && elev_max <= kHalfPi)) {
    in.FailAt(elev_at, "camera elevation band [" + Num(elev_min) + ", " + Num(elev_max) +
                           "] rad: expected -pi/2 <= min < max <= pi/2");
  }
  const size_t kind_at = in.offset();
  const uint8_t detector_code = in.U8();
  std::optional<DetectorKind> detector;
  for (DetectorKind k : {DetectorKind::kOrbUpright, DetectorKind::kAkazeUpright, DetectorKind::kSift,
                         DetectorKind::kOrb}) {
    if (static_cast<uint8_t>(k) == detector_code) detector = k;
  }
  if (!detector) in.FailAt(kind_at, "unknown detector kind " + std::to_string(detector_code));
  const uint8_t descriptor_code = in.U8();
  if (descriptor_code != static_cast<uint8_t>(DescriptorKind::kBinary) &&
      descriptor_code != static_cast<uint8_t>(DescriptorKind::kFloat)) {
    in.FailAt(kind_at + 1, "unknown descriptor kind " + std::to_string(descriptor_code));
  }
  const auto descriptor_kind = static_cast<DescriptorKind>(descriptor_code);
  const size_t dims_at = in.offset();
  const uint32_t dims = in.U32();
  if (dims == 0 || dims > kMaxDescriptorDims) {
    in.FailAt(dims_at, "descriptor dims " + std::to_string(dims) + ": expected 1 .. " +
                           std::to_string(kMaxDescriptorDims));
  }
  const EquirectCamera camera(static_cast<int>(width), static_cast<int>(height), elev_min, elev_max);
  const uint64_t row_bytes =
      descriptor_kind == DescriptorKind::kBinary ? dims : uint64_t{dims} * sizeof(float);
  const uint64_t n = in.ReadCount(kKeypointBytes + row_bytes, "keypoints");

  std::vector<ViewKeypoint> keypoints(static_cast<size_t>(n));
  for (ViewKeypoint& k : keypoints) {
    const size_t at = in.offset();
    k.pixel.u = in.F64();
    k.pixel.v = in.F64();
    k.response = in.F32();
    k.size_px = in.F32();
    k.octave = in.I32();
    if (!(k.pixel.u >= -0.5 && k.pixel.u < width - 0.5 && k.pixel.v >= -0.5 &&
          k.pixel.v <= height - 0.5)) {
      in.FailAt(at, "keypoint pixel (" + Num(k.pixel.u) + ", " + Num(k.pixel.v) +
                        ") outside the " + std::to_string(width) + " x " + std::to_string(height) +
                        " image");
    }
    if (!std::isfinite(k.response) || !std::isfinite(k.size_px) || k.size_px < 0) {
      in.FailAt(at + 16, "keypoint response/size not finite or size negative");
    }
  }
  DescriptorMatrix descriptors(descriptor_kind, static_cast<int>(dims));
  descriptors.Reserve(keypoints.size());
  if (descriptor_kind == DescriptorKind::kBinary) {
    for (size_t i = 0; i < keypoints.size(); ++i) descriptors.AppendBinary(in.Bytes(dims));
  } else {
    std::vector<float> row(dims);
    for (size_t i = 0; i < keypoints.size(); ++i) {
      const size_t at = in.offset();
      in.F32Array(row);
      for (float x : row) {
        if (!std::isfinite(x)) in.FailAt(at, "non-finite descriptor value");
      }
      descriptors.AppendFloat(row);
    }
  }
  return SphericalView(camera, *detector, std::move(keypoints), std::move(descriptors));
}

std::vector<uint8_t> SerializeViewFile(const SphericalView& view) {
  ContainerWriter writer(kViewFileKind, kViewFormatVersion);
  ByteWriter payload;
  EncodeView(view, payload);
  writer.Add(kViewChunk, std::move(payload));
  return writer.Serialize();
}

namespace {
SphericalView FromContainer(const Container& container) {
  ByteReader reader = container.Reader(kViewChunk);
  SphericalView view = DecodeView(reader);
  reader.ExpectEnd();
  return view;
}
}  // namespace

SphericalView ParseViewFile(std::span<const uint8_t> bytes, const std::string& source_name) {
  return FromContainer(Container::Parse(bytes, source_name, kViewFileKind, kViewFormatVersion));
}

void WriteViewFile(const SphericalView& view, const std::string& path) {
  ContainerWriter writer(kViewFileKind, kViewFormatVersion);
  ByteWriter payload;
  EncodeView(view, payload);
  writer.Add(kViewChunk, std::move(payload));
  writer.WriteFile(path);
}

SphericalView ReadViewFile(const std::string& path) {
  return FromContainer(Container::ReadFile(path, kViewFileKind, kViewFormatVersion));
}

}  // namespace evermap::vision
