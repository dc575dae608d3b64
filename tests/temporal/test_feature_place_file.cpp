// .evpl files (feature_place_file.h): the round trip keeps timelines and
// models (prediction at every order after load, building resumes exactly),
// and every kind of corruption - truncation, flipped bytes, wrong magic,
// kind or version, inconsistent counts - is a DataError naming the file
// that changes nothing on disk; the old file stays loadable.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "evermap/core/container.h"
#include "evermap/core/error.h"
#include "evermap/core/pose2d.h"
#include "evermap/temporal/feature_place_file.h"
#include "evermap/temporal/frame.h"
#include "feature_scene.h"
#include "test_files.h"

namespace evermap::temporal {
namespace {

namespace fs = std::filesystem;
using testing::At;
using testing::Presence;

std::vector<std::vector<testing::SceneFeature>> Scenes() {
  std::mt19937_64 rng(4);
  std::vector<std::vector<testing::SceneFeature>> scenes;
  for (int i = 0; i < 2; ++i) {
    auto s = testing::RandomFeatures(20, Presence::kAlways, rng);
    const auto o = testing::RandomFeatures(10, Presence::kOfficeHours, rng);
    s.insert(s.end(), o.begin(), o.end());
    scenes.push_back(s);
  }
  return scenes;
}

FeaturePlaceMap SmallMap(bool fit = true) {
  FeaturePlaceMap map;
  map.AddPlace({"kitchen", {1.0, 2.0, 0.5}});
  map.AddPlace({"sofa", {-3.0, 4.0, -1.0}});
  const auto scenes = Scenes();
  std::mt19937_64 rng(6);
  for (double h = 0; h < 4 * 24; h += 1.0) {
    for (size_t i = 0; i < 2; ++i) {
      const Ticks t = At(0, h + 0.1 * static_cast<double>(i));
      map.AddObservation(i, t, testing::Observe(scenes[i], t, rng));
    }
  }
  if (fit) map.Fit();
  return map;
}

void ExpectSamePlaces(const FeaturePlaceMap& a, const FeaturePlaceMap& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    const FeaturePlace &pa = a.place(i), &pb = b.place(i);
    EXPECT_EQ(pa.name(), pb.name());
    EXPECT_DOUBLE_EQ(pa.def().pose.yaw, pb.def().pose.yaw);
    ASSERT_EQ(pa.feature_count(), pb.feature_count());
    ASSERT_EQ(pa.observation_count(), pb.observation_count());
    EXPECT_TRUE(std::equal(pa.observation_times().begin(), pa.observation_times().end(),
                           pb.observation_times().begin()));
    EXPECT_EQ(pa.descriptors(), pb.descriptors());
    for (size_t j = 0; j < pa.feature_count(); ++j) {
      EXPECT_EQ(pa.bearings()[j], pb.bearings()[j]);
      EXPECT_EQ(pa.JoinedAt(j), pb.JoinedAt(j));
      EXPECT_EQ(pa.SeenCount(j), pb.SeenCount(j));
      for (size_t e = 0; e < pa.observation_count(); ++e) ASSERT_EQ(pa.Seen(j, e), pb.Seen(j, e));
    }
  }
}

TEST(FeaturePlaceFile, RoundTripKeepsTimelinesAndModelsOfEveryOrder) {
  const FeaturePlaceMap a = SmallMap();
  const evermap::testing::TempDir dir;
  const std::string path = (dir / "office.evpl").string();
  SaveFeaturePlaceMap(a, path);
  const FeaturePlaceMap b = LoadFeaturePlaceMap(path);
  ExpectSamePlaces(a, b);
  ASSERT_TRUE(b.fitted());
  const double t = ToUnixSeconds(At(5, 10.5));
  for (size_t i = 0; i < a.size(); ++i) {
    for (int order = 0; order <= 4; ++order) EXPECT_EQ(a.place(i).Predict(t, order), b.place(i).Predict(t, order));
  }
  EXPECT_EQ(SerializeFeaturePlaceMap(a), SerializeFeaturePlaceMap(b));
  // An unfitted map round-trips too and fits to the same models.
  FeaturePlaceMap c = ParseFeaturePlaceMap(SerializeFeaturePlaceMap(SmallMap(false)), "unfitted.evpl");
  EXPECT_FALSE(c.fitted());
  c.Fit();
  EXPECT_EQ(SerializeFeaturePlaceMap(c), SerializeFeaturePlaceMap(a));
}

TEST(FeaturePlaceFile, BuildingResumesAfterLoadingAsIfNeverSaved) {
  FeaturePlaceMap a = SmallMap(false);
  FeaturePlaceMap b = ParseFeaturePlaceMap(SerializeFeaturePlaceMap(a), "resume.evpl");
  const auto scenes = Scenes();
  std::mt19937_64 ra(77), rb(77);
  for (double h = 96; h < 120; h += 1.0) {
    const Ticks t = At(0, h);
    const FeatureObservationSummary sa = a.AddObservation(0, t, testing::Observe(scenes[0], t, ra));
    const FeatureObservationSummary sb = b.AddObservation(0, t, testing::Observe(scenes[0], t, rb));
    EXPECT_EQ(sa.verified, sb.verified);
    EXPECT_EQ(sa.joined, sb.joined);
  }
  a.Fit();
  b.Fit();
  EXPECT_EQ(SerializeFeaturePlaceMap(a), SerializeFeaturePlaceMap(b));
}

void ExpectDataErrorNaming(const std::vector<uint8_t>& bytes, const std::string& source, const std::string& what) {
  try {
    (void)ParseFeaturePlaceMap(bytes, source);
    ADD_FAILURE() << what << ": accepted";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find(source), std::string::npos) << what << ": " << e.what();
  }
}

// The container rebuilt with `edit` applied to one chunk payload (valid
// CRCs: only the decoder can catch what `edit` did).
std::vector<uint8_t> Rebuild(const std::vector<uint8_t>& bytes, FourCC kind, uint32_t version,
                             const std::function<void(FourCC, std::vector<uint8_t>&)>& edit = {}) {
  const Container c = Container::Parse(bytes, "good.evpl", FourCC("EVPL"), kFeaturePlaceFileVersion);
  ContainerWriter w(kind, version);
  for (const ContainerChunk& chunk : c.chunks()) {
    std::vector<uint8_t> payload(chunk.payload.begin(), chunk.payload.end());
    if (edit) edit(chunk.tag, payload);
    w.Add(chunk.tag, std::move(payload));
  }
  return w.Serialize();
}

// Offset of the feature count in a PLAC payload.
size_t FeatureCountOffset(const std::vector<uint8_t>& payload) {
  ByteReader r(payload, "plac");
  (void)r.String(256);
  (void)ReadPose2D(r, "pose");
  const uint64_t e = r.VarU64();
  (void)r.I64();
  for (uint64_t i = 1; i < e; ++i) (void)r.VarU64();
  return r.offset();
}

TEST(FeaturePlaceFile, EveryKindOfCorruptionIsADataErrorNamingTheFile) {
  const std::vector<uint8_t> bytes = SerializeFeaturePlaceMap(SmallMap());
  for (double f : {0.0, 0.1, 0.5, 0.99}) {
    ExpectDataErrorNaming({bytes.begin(), bytes.begin() + static_cast<long>(f * bytes.size())}, "cut.evpl",
                          "truncated at " + std::to_string(f));
  }
  std::mt19937_64 rng(42);
  std::uniform_int_distribution<size_t> pos(0, bytes.size() - 1);
  for (int i = 0; i < 60; ++i) {
    std::vector<uint8_t> bad = bytes;
    bad[pos(rng)] ^= static_cast<uint8_t>(1u << (i % 8));
    ExpectDataErrorNaming(bad, "flip.evpl", "flip " + std::to_string(i));
  }
  std::vector<uint8_t> magic = bytes;
  magic[1] = 'X';
  ExpectDataErrorNaming(magic, "magic.evpl", "wrong magic");
  ExpectDataErrorNaming(Rebuild(bytes, FourCC("EVTM"), 1), "kind.evpl", "wrong kind");
  ExpectDataErrorNaming(Rebuild(bytes, FourCC("EVPL"), 2), "version.evpl", "newer version");
  // Inconsistent counts with valid checksums.
  for (int delta : {-1, +1}) {
    ExpectDataErrorNaming(Rebuild(bytes, FourCC("EVPL"), 1,
                                  [&](FourCC tag, std::vector<uint8_t>& p) {
                                    if (tag != FourCC("PLAC")) return;
                                    const size_t at = FeatureCountOffset(p);
                                    p[at] = static_cast<uint8_t>(p[at] + delta);  // < 128 features: one byte
                                  }),
                          "features.evpl", "feature count " + std::to_string(delta));
  }
  ExpectDataErrorNaming(Rebuild(bytes, FourCC("EVPL"), 1,
                                [](FourCC tag, std::vector<uint8_t>& p) {
                                  if (tag != FourCC("PLAC")) return;
                                  ByteReader r(p, "plac");
                                  (void)r.String(256);
                                  (void)ReadPose2D(r, "pose");
                                  p[r.offset()] = static_cast<uint8_t>(p[r.offset()] + 1);  // observations
                                }),
                        "observations.evpl", "observation count");
  ExpectDataErrorNaming(Rebuild(bytes, FourCC("EVPL"), 1,
                                [](FourCC tag, std::vector<uint8_t>& p) {
                                  if (tag == FourCC("PLAC")) p.pop_back();  // a model byte short
                                }),
                        "short.evpl", "short place chunk");
  ExpectDataErrorNaming(Rebuild(bytes, FourCC("EVPL"), 1,
                                [](FourCC tag, std::vector<uint8_t>& p) {
                                  if (tag == FourCC("OPTS")) p[0] = 3;  // max_order 3: models of order 4 left over
                                }),
                        "order.evpl", "max_order");
  // Duplicate place names.
  const Container c = Container::Parse(bytes, "good.evpl", FourCC("EVPL"), kFeaturePlaceFileVersion);
  ContainerWriter dup(FourCC("EVPL"), kFeaturePlaceFileVersion);
  dup.Add(FourCC("OPTS"), c.Get(FourCC("OPTS")).payload);
  dup.Add(FourCC("PLAC"), c.Chunks(FourCC("PLAC"))[0].payload);
  dup.Add(FourCC("PLAC"), c.Chunks(FourCC("PLAC"))[0].payload);
  ExpectDataErrorNaming(dup.Serialize(), "dup.evpl", "duplicate place");
  ContainerWriter no_opts(FourCC("EVPL"), kFeaturePlaceFileVersion);
  ExpectDataErrorNaming(no_opts.Serialize(), "noopts.evpl", "missing options");
}

TEST(FeaturePlaceFile, CorruptFilesChangeNothingAndTheOldFileStaysLoadable) {
  const FeaturePlaceMap map = SmallMap();
  const evermap::testing::TempDir dir;
  const fs::path good = dir / "good.evpl";
  SaveFeaturePlaceMap(map, good.string());
  const std::vector<uint8_t> bytes = evermap::testing::ReadBytes(good);
  const fs::path bad = dir / "bad.evpl";
  std::vector<uint8_t> damaged = bytes;
  damaged[damaged.size() / 2] ^= 0x10;
  evermap::testing::WriteBytes(bad, damaged);
  try {
    (void)LoadFeaturePlaceMap(bad.string());
    ADD_FAILURE() << "damaged file loaded";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(evermap::testing::ReadBytes(bad), damaged);
  // A failed save (no such directory) leaves nothing behind; saving over the
  // old file replaces it whole, with no temporary left.
  EXPECT_THROW(SaveFeaturePlaceMap(map, (dir / "missing" / "x.evpl").string()), IoError);
  EXPECT_EQ(evermap::testing::ReadBytes(good), bytes);
  ExpectSamePlaces(LoadFeaturePlaceMap(good.string()), map);
  SaveFeaturePlaceMap(SmallMap(false), good.string());
  EXPECT_FALSE(LoadFeaturePlaceMap(good.string()).fitted());
  size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir.path())) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 2u);  // good.evpl and bad.evpl
  EXPECT_THROW(LoadFeaturePlaceMap((dir / "none.evpl").string()), IoError);
}

}  // namespace
}  // namespace evermap::temporal
