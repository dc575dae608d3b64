// Model files: both kinds round-trip through the container, and every
// truncation or flipped bit of a saved file is a clear DataError.
#include "evermap/spectral/model_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "evermap/core/error.h"
#include "test_files.h"

namespace evermap::spectral {
namespace {

UniformModel SmallUniform() {
  std::vector<SampleState> s;
  std::mt19937 rng(7);
  for (int i = 0; i < 500; ++i) {
    const bool on = (i % 100) < 30;
    s.push_back(rng() % 17 == 0 ? SampleState::kUnknown
                                : (on ^ (rng() % 23 == 0) ? SampleState::kOne : SampleState::kZero));
  }
  UniformOptions o;
  o.order = 3;
  return UniformModel::Fit(100.0, 60.0, s, o);
}

NonUniformModel SmallNonUniform() {
  NonUniformOptions o;
  o.base_period_s = 86400.0;
  o.harmonics = 6;
  o.order = 2;
  NonUniformModel m(o, 0.0);
  std::mt19937 rng(11);
  double t = 0;
  for (int i = 0; i < 300; ++i) {
    t += 600.0 + static_cast<double>(rng() % 600);
    const double hour = std::fmod(t, 86400.0) / 3600.0;
    m.Add(t, hour > 9 && hour < 17 ? 1.0 : 0.0);
  }
  return m;
}

TEST(ModelFile, UniformRoundTripsLosslessly) {
  const UniformModel m = SmallUniform();
  evermap::testing::TempDir dir;
  const std::string path = (dir / "u.fre").string();
  SaveModel(path, m);
  const Model loaded = LoadModel(path);
  ASSERT_TRUE(std::holds_alternative<UniformModel>(loaded));
  const auto& u = std::get<UniformModel>(loaded);
  EXPECT_STREQ(KindName(loaded), "uniform");
  EXPECT_EQ(u.sample_count(), m.sample_count());
  EXPECT_EQ(u.gain(), m.gain());
  ASSERT_EQ(u.components().size(), m.components().size());
  for (int64_t i = 0; i < m.sample_count(); ++i) {
    ASSERT_EQ(u.RetrieveSample(i), m.RetrieveSample(i)) << i;
  }
  for (double t = 0; t < 40000; t += 777) EXPECT_EQ(u.Estimate(t), m.Estimate(t));
}

TEST(ModelFile, NonUniformRoundTripsAndResumes) {
  NonUniformModel m = SmallNonUniform();
  const Model loaded = DecodeModel(EncodeModel(m), "mem.fre");
  ASSERT_TRUE(std::holds_alternative<NonUniformModel>(loaded));
  NonUniformModel resumed = std::get<NonUniformModel>(loaded);
  EXPECT_EQ(resumed.sample_count(), m.sample_count());
  for (double t = 0; t < 200000; t += 1234) EXPECT_EQ(resumed.Estimate(t), m.Estimate(t));
  m.Add(300000.0, 1.0);
  resumed.Add(300000.0, 1.0);
  for (double t = 0; t < 400000; t += 4321) EXPECT_NEAR(resumed.Estimate(t), m.Estimate(t), 1e-12);
}

TEST(ModelFile, EveryTruncationAndBitFlipIsRejected) {
  for (const Model& m : {Model(SmallUniform()), Model(SmallNonUniform())}) {
    const std::vector<uint8_t> bytes = EncodeModel(m);
    for (size_t cut = 0; cut < bytes.size(); ++cut) {
      const std::vector<uint8_t> part(bytes.begin(), bytes.begin() + cut);
      EXPECT_THROW(DecodeModel(part, "cut.fre"), DataError) << "cut at " << cut;
    }
    std::mt19937 rng(5);
    for (int i = 0; i < 300; ++i) {
      std::vector<uint8_t> flipped = bytes;
      flipped[rng() % flipped.size()] ^= static_cast<uint8_t>(1u << (rng() % 8));
      EXPECT_THROW(DecodeModel(flipped, "flip.fre"), DataError);
    }
  }
}

TEST(ModelFile, MessagesNameTheFile) {
  evermap::testing::TempDir dir;
  const auto path = dir / "door.fre";
  evermap::testing::WriteBytes(path, {1, 2, 3, 4});
  try {
    LoadModel(path.string());
    FAIL();
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_THROW(LoadModel((dir / "missing.fre").string()), IoError);
}

}  // namespace
}  // namespace evermap::spectral
