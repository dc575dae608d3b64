#include "evermap/vision/spherical_view.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "evermap/core/container.h"
#include "evermap/core/error.h"
#include "evermap/vision/angles.h"
#include "test_files.h"

namespace evermap::vision {
namespace {

SphericalView MakeView(DescriptorKind kind, int dims, size_t n, uint32_t seed) {
  const EquirectCamera cam(1024, 320, DegToRad(-40), DegToRad(70));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 1023.49), v(-0.5, 319.5);
  std::uniform_int_distribution<int> byte(0, 255);
  std::normal_distribution<float> value(0, 1);
  std::vector<ViewKeypoint> kps;
  DescriptorMatrix d(kind, dims);
  for (size_t i = 0; i < n; ++i) {
    kps.push_back({{u(rng), v(rng)}, value(rng), 31.0f * (1 + static_cast<float>(i % 3)), static_cast<int>(i % 8)});
    if (kind == DescriptorKind::kBinary) {
      std::vector<uint8_t> row(static_cast<size_t>(dims));
      for (auto& b : row) b = static_cast<uint8_t>(byte(rng));
      d.AppendBinary(row);
    } else {
      std::vector<float> row(static_cast<size_t>(dims));
      for (auto& x : row) x = value(rng);
      d.AppendFloat(row);
    }
  }
  return SphericalView(cam, kind == DescriptorKind::kBinary ? DetectorKind::kOrbUpright : DetectorKind::kSift,
                       std::move(kps), std::move(d));
}

TEST(SphericalView, BearingsFollowTheCamera) {
  const SphericalView view = MakeView(DescriptorKind::kBinary, 32, 100, 1);
  ASSERT_EQ(view.bearings().size(), 100u);
  for (size_t i = 0; i < view.size(); ++i) {
    EXPECT_NEAR((view.bearings()[i] - view.camera().PixelToBearing(view.keypoints()[i].pixel)).norm(), 0, 0);
    EXPECT_NEAR(view.Azimuth(i), view.camera().Azimuth(view.keypoints()[i].pixel.u), 1e-12);
  }
}

TEST(SphericalView, FileRoundTrip) {
  evermap::testing::TempDir dir;
  for (const SphericalView& view :
       {MakeView(DescriptorKind::kBinary, 32, 500, 2), MakeView(DescriptorKind::kBinary, 61, 20, 3),
        MakeView(DescriptorKind::kFloat, 128, 50, 4), SphericalView()}) {
    const std::string path = (dir / "v.evsv").string();
    WriteViewFile(view, path);
    const SphericalView back = ReadViewFile(path);
    EXPECT_TRUE(back == view);
    EXPECT_EQ(back.bearings(), view.bearings());
    EXPECT_TRUE(ParseViewFile(SerializeViewFile(view), "mem") == view);
  }
}

TEST(SphericalView, EmbedsAsAChunkPayload) {
  const SphericalView a = MakeView(DescriptorKind::kBinary, 32, 10, 5);
  const SphericalView b = MakeView(DescriptorKind::kFloat, 128, 7, 6);
  ByteWriter w;
  EncodeView(a, w);
  EncodeView(b, w);
  const std::vector<uint8_t> bytes = w.Take();
  ByteReader r(bytes, "two views");
  EXPECT_TRUE(DecodeView(r) == a);
  EXPECT_TRUE(DecodeView(r) == b);
  EXPECT_TRUE(r.AtEnd());
}

TEST(SphericalView, CorruptFilesAreDataErrors) {
  const std::vector<uint8_t> good = SerializeViewFile(MakeView(DescriptorKind::kBinary, 32, 40, 7));
  for (double cut : {0.0, 0.1, 0.5, 0.99}) {
    const std::vector<uint8_t> truncated(good.begin(), good.begin() + static_cast<long>(good.size() * cut));
    EXPECT_THROW(ParseViewFile(truncated, "cut"), DataError) << cut;
  }
  std::mt19937 rng(99);
  for (int k = 0; k < 50; ++k) {
    std::vector<uint8_t> flipped = good;
    flipped[rng() % flipped.size()] ^= static_cast<uint8_t>(1u << (rng() % 8));
    EXPECT_THROW(ParseViewFile(flipped, "flip"), DataError);
  }
}

// Payloads with valid checksums but invalid content (bypassing the CRC).
TEST(SphericalView, InvalidFieldsAreDataErrors) {
  auto expect_error = [](const std::vector<uint8_t>& payload, const std::string& needle) {
    ByteReader r(payload, "payload");
    try {
      DecodeView(r);
      ADD_FAILURE() << "no error for " << needle;
    } catch (const DataError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  ByteWriter w;
  EncodeView(MakeView(DescriptorKind::kBinary, 32, 3, 8), w);
  const std::vector<uint8_t> good = w.Take();
  std::vector<uint8_t> bad = good;
  bad[0] = bad[1] = bad[2] = bad[3] = 0;  // width 0
  expect_error(bad, "camera size");
  bad = good;
  bad[24] = 9;  // detector kind
  expect_error(bad, "detector kind");
  bad = good;
  bad[25] = 7;  // descriptor kind
  expect_error(bad, "descriptor kind");
  bad = good;
  bad[30] = 0x7f;  // keypoint count far beyond the data
  expect_error(bad, "keypoints");
  bad = good;
  const double outside = 5000.0;  // first keypoint's u
  std::memcpy(bad.data() + 31, &outside, 8);
  expect_error(bad, "outside");
}

}  // namespace
}  // namespace evermap::vision
