// The spectral octree: node size, ray casting, unknown cells, cell models.
#include <gtest/gtest.h>

#include <octomap/OcTreeNode.h>

#include "evermap/core/error.h"
#include "evermap/temporal/place_map.h"
#include "evermap/temporal/spectral_octree.h"
#include "synthetic_place.h"

namespace evermap::temporal {
namespace {

using testing::Monday;
using testing::SyntheticScan;

TEST(SpectralOctree, NodeIsAsLargeAsAStandardOctoMapNode) {
  // The cell index replaces OcTreeNode's float log-odds.
  EXPECT_EQ(sizeof(SpectralNode), sizeof(octomap::OcTreeNode));
}

TEST(SpectralOctree, TouchCreatesFullDepthLeavesAndCellAtFindsThem) {
  SpectralOcTree tree(0.05);
  const octomap::OcTreeKey k = tree.coordToKey(1.0, -2.0, 0.5);
  EXPECT_EQ(tree.CellAt(k), kNoCell);
  tree.Touch(k)->set_cell(7);
  EXPECT_EQ(tree.CellAt(k), 7u);
  EXPECT_EQ(tree.CellAt(tree.coordToKey(1.06, -2.0, 0.5)), kNoCell);
  EXPECT_EQ(tree.getNumLeafNodes(), 1u);
  EXPECT_EQ(tree.size(), 17u);  // root + 16 levels
}

TEST(KeySet, InsertContainsClearKeepOrder) {
  KeySet s;
  for (uint64_t k = 0; k < 5000; ++k) EXPECT_TRUE(s.Insert(k * 7919));
  EXPECT_FALSE(s.Insert(7919));
  EXPECT_TRUE(s.Contains(4999 * 7919));
  EXPECT_EQ(s.keys().size(), 5000u);
  EXPECT_EQ(s.keys()[3], 3u * 7919);
  s.Clear();
  EXPECT_FALSE(s.Contains(7919));
  EXPECT_TRUE(s.Insert(7919));
  s.Clear();
  for (uint64_t k = 0; k < 10; ++k) s.Insert(k);
  s.Clear();  // partial clear path
  for (uint64_t k = 0; k < 10; ++k) EXPECT_FALSE(s.Contains(k));
}

TEST(CastScan, EndpointOccupiedCellsBeforeFreeNothingBehind) {
  SpectralOcTree tree(0.1);
  ScanCells cells;
  const Cloud pts = {Eigen::Vector3f(2.05f, 0.05f, 0.05f)};
  CastScan(tree, Eigen::Vector3f(0.05f, 0.05f, 0.05f), pts, {0.1, 5.0}, cells);
  ASSERT_EQ(cells.occupied.keys().size(), 1u);
  EXPECT_EQ(UnpackKey(cells.occupied.keys()[0]), tree.coordToKey(2.05, 0.05, 0.05));
  EXPECT_EQ(cells.free.keys().size(), 20u);  // x cells 0.0 .. 1.9
  EXPECT_TRUE(cells.free.Contains(PackKey(tree.coordToKey(1.95, 0.05, 0.05))));
  EXPECT_FALSE(cells.free.Contains(PackKey(tree.coordToKey(2.15, 0.05, 0.05))));
}

TEST(CastScan, LongReturnsOnlyClearSpaceUpToMaxRangeAndOccupiedWins) {
  SpectralOcTree tree(0.1);
  ScanCells cells;
  const Eigen::Vector3f o(0.05f, 0.05f, 0.05f);
  const Cloud far = {Eigen::Vector3f(9.05f, 0.05f, 0.05f)};
  CastScan(tree, o, far, {0.1, 3.0}, cells);
  EXPECT_TRUE(cells.occupied.keys().empty());
  EXPECT_EQ(cells.free.keys().size(), 31u);  // 0.0 .. 3.0 inclusive of the cut cell
  // A return inside another ray's free path stays occupied.
  const Cloud two = {Eigen::Vector3f(1.05f, 0.05f, 0.05f), Eigen::Vector3f(2.05f, 0.05f, 0.05f)};
  CastScan(tree, o, two, {0.1, 3.0}, cells);
  EXPECT_EQ(cells.occupied.keys().size(), 2u);
  EXPECT_FALSE(cells.free.Contains(PackKey(tree.coordToKey(1.05, 0.05, 0.05))));
}

TEST(CastScan, FiveCentimetreResolutionWorks) {
  SpectralOcTree tree(0.05);
  ScanCells cells;
  const Cloud pts = SyntheticScan(Monday());
  CastScan(tree, Eigen::Vector3f(0, 0, 1), pts, {0.1, 5.0}, cells);
  EXPECT_GT(cells.occupied.keys().size(), 150u);
  EXPECT_GT(cells.free.keys().size(), 20 * cells.occupied.keys().size());
}

OctreeOptions Options(double res) {
  OctreeOptions o;
  o.resolution_m = res;
  o.max_order = 4;
  return o;
}

PlaceMap SyntheticMap(int days, double res = 0.25) {
  PlaceMapBuilder b({"lab", {}}, Options(res));
  for (int h = 0; h < days * 24; ++h) {
    const Ticks t = Monday() + Ticks{h} * 3600 * kTicksPerSecond;
    const Cloud pts = SyntheticScan(t);
    b.Insert(t, Eigen::Vector3f(0, 0, 1), pts);
  }
  return b.Finish();
}

double PredictAt(const PlaceMap& m, const Eigen::Vector3d& p, const std::string& when, int order) {
  const uint32_t c = m.tree().CellAt(m.tree().coordToKey(p.x(), p.y(), p.z()));
  EXPECT_NE(c, kNoCell);
  if (c == kNoCell) return -1;
  float out = 0;
  m.PredictCells(ToUnixSeconds(ParseIsoUtc(when)), order, std::span<const uint32_t>(&c, 1), std::span<float>(&out, 1));
  return out;
}

TEST(PlaceMap, WeekdayObjectIsPredictedOnTuesdayMorningNotAtNightNorOnSunday) {
  const PlaceMap m = SyntheticMap(21);
  const Eigen::Vector3d box(2.1, 0.1, 1.1), wall(4.1, 0.1, 1.1);
  // After three weeks of hourly observations (a week later than the data).
  EXPECT_GE(PredictAt(m, box, "2026-11-24T10:00", 4), 0.5);
  EXPECT_LT(PredictAt(m, box, "2026-11-25T02:00", 4), 0.5);
  EXPECT_LT(PredictAt(m, box, "2026-11-29T10:00", 4), 0.5);
  // The static model cannot tell: the box is there 24 % of the time.
  EXPECT_LT(PredictAt(m, box, "2026-11-24T10:00", 0), 0.5);
  EXPECT_NEAR(PredictAt(m, box, "2026-11-24T10:00", 0), 40.0 / 168.0, 0.01);
  // The wall behind it is seen only when the box is away, and is always
  // occupied then: its gaps do not lower it.
  EXPECT_NEAR(PredictAt(m, wall, "2026-11-24T10:00", 4), 1.0, 1e-4);
  EXPECT_GT(m.cells().dynamic_count(), 0u);
  EXPECT_LT(m.cells().dynamic_count(), m.cell_count() / 4);
}

TEST(PlaceMap, UnknownCellsDoNotBiasACellsModel) {
  // A cell seen only in the daytime (the sensor looks elsewhere at night)
  // and always occupied then has gain 1; treating the gaps as free would
  // give 8/24.
  PlaceMapBuilder b({"lab", {}}, Options(0.25));
  const Cloud side = {Eigen::Vector3f(0.1f, 3.05f, 1.0f)};
  const Cloud front = {Eigen::Vector3f(3.05f, 0.1f, 1.0f)};
  for (int h = 0; h < 14 * 24; ++h) {
    const Ticks t = Monday() + Ticks{h} * 3600 * kTicksPerSecond;
    const bool day = h % 24 >= 9 && h % 24 < 17;
    b.Insert(t, Eigen::Vector3f(0.1f, 0.1f, 1.0f), day ? side : front);
  }
  const PlaceMap m = b.Finish();
  const uint32_t c = m.tree().CellAt(m.tree().coordToKey(0.1, 3.05, 1.0));
  ASSERT_NE(c, kNoCell);
  EXPECT_NEAR(m.cells().Gain(c), 1.0, 1e-4);
  EXPECT_TRUE(m.cells().ComponentsOf(c).empty());
  EXPECT_NEAR(PredictAt(m, {0.1, 3.05, 1.0}, "2026-11-20T02:00", 4), 1.0, 1e-4);
  // And a cell never seen is not in the map at all.
  EXPECT_EQ(m.tree().CellAt(m.tree().coordToKey(-3.0, 0.1, 1.0)), kNoCell);
}

TEST(PlaceMap, CellsAreNumberedInKeyOrderAndOrdersArePrefixes) {
  const PlaceMap m = SyntheticMap(8);
  const std::vector<uint64_t> keys = m.CellKeys();
  ASSERT_EQ(keys.size(), m.cell_count());
  for (size_t i = 1; i < keys.size(); ++i) ASSERT_LT(keys[i - 1], keys[i]);
  const double t = ToUnixSeconds(ParseIsoUtc("2026-11-12T13:00"));
  const std::vector<float> all = m.PredictAll(t, 4);
  std::vector<uint32_t> idx(m.cell_count());
  for (uint32_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::vector<float> slow(idx.size());
  m.PredictCells(t, 4, idx, slow);
  for (size_t i = 0; i < all.size(); ++i) ASSERT_NEAR(all[i], slow[i], 1e-5);
}

// The cells of two maps have the same keys, gains and components.
void ExpectSameCells(const PlaceMap& a, const PlaceMap& b) {
  ASSERT_EQ(a.CellKeys(), b.CellKeys());
  for (size_t c = 0; c < a.cell_count(); ++c) {
    ASSERT_EQ(a.cells().Gain(c), b.cells().Gain(c)) << "cell " << c;
    const auto ca = a.cells().ComponentsOf(c), cb = b.cells().ComponentsOf(c);
    ASSERT_EQ(ca.size(), cb.size()) << "cell " << c;
    for (size_t i = 0; i < ca.size(); ++i) {
      ASSERT_EQ(ca[i].candidate, cb[i].candidate);
      ASSERT_EQ(ca[i].re, cb[i].re);
      ASSERT_EQ(ca[i].im, cb[i].im);
    }
  }
}

TEST(PlaceMapBuilder, MemoryIsBoundedByTheCellsNotByTheObservations) {
  // A static scene observed hourly: every sample goes into the streamed
  // sums, none is kept, so 800 more observations cost only their times
  // (8 bytes each, twice for the vector's growth) while keeping the samples
  // (4 bytes each) would cost 800 x the cells of one scan.
  PlaceMapBuilder b({"lab", {}}, Options(0.25));
  const Cloud scan = SyntheticScan(Monday());  // midnight: no object
  auto insert = [&](int from, int to) {
    for (int h = from; h < to; ++h) b.Insert(Monday() + Ticks{h} * 3600 * kTicksPerSecond, {0, 0, 1}, scan);
  };
  insert(0, 200);
  const size_t before = b.MemoryBytes();
  const uint64_t samples_before = b.Finish().stats().samples;
  insert(200, 1000);
  const size_t after = b.MemoryBytes();
  const uint64_t new_samples = b.Finish().stats().samples - samples_before;
  EXPECT_LE(after - before, 800u * 8u * 2u + 1024u);
  EXPECT_GT(new_samples * 4, 50 * (after - before));  // what keeping the samples would cost
}

TEST(PlaceMapBuilder, ObservationsOutOfOrderWithinTheWindowGiveTheSortedModel) {
  // Three weeks of the weekday object, hourly, inserted in order and with
  // every block of 48 observations reversed (each up to 47 frames late).
  const int hours = 21 * 24;
  auto stamp = [](int h) { return Monday() + Ticks{h} * 3600 * kTicksPerSecond; };
  PlaceMapBuilder sorted({"lab", {}}, Options(0.25)), shuffled({"lab", {}}, Options(0.25));
  for (int h = 0; h < hours; ++h) sorted.Insert(stamp(h), {0, 0, 1}, SyntheticScan(stamp(h)));
  for (int block = 0; block < hours; block += 48) {
    for (int h = std::min(block + 48, hours) - 1; h >= block; --h) {
      shuffled.Insert(stamp(h), {0, 0, 1}, SyntheticScan(stamp(h)));
    }
  }
  static_assert(PlaceMapBuilder::kReorderFrames >= 48);
  const PlaceMap a = sorted.Finish(), b = shuffled.Finish();
  EXPECT_GT(a.cells().dynamic_count(), 0u);
  ExpectSameCells(a, b);
  EXPECT_EQ(a.stats().samples, b.stats().samples);
}

TEST(PlaceMapBuilder, AnObservationLaterThanTheWindowIsRefusedAndChangesNothing) {
  PlaceMapBuilder b({"lab", {}}, Options(0.25));
  const Cloud scan = SyntheticScan(Monday());
  const int n = static_cast<int>(PlaceMapBuilder::kReorderFrames) + 2;
  for (int h = 1; h <= n; ++h) b.Insert(Monday() + Ticks{h} * 3600 * kTicksPerSecond, {0, 0, 1}, scan);
  // Hours 1 and 2 have been fed to the models: hour 0 comes too late, hour 2
  // (equal to the latest fed) is still fine.
  const size_t cells = b.cell_count();
  try {
    b.Insert(Monday(), {0, 0, 1}, SyntheticScan(Monday() + 10 * 3600 * kTicksPerSecond));
    ADD_FAILURE() << "no error";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("place lab: an observation at 2026-11-02T00:00"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(b.cell_count(), cells);
  EXPECT_EQ(b.Finish().stats().frames, static_cast<uint64_t>(n));
  EXPECT_NO_THROW(b.Insert(Monday() + 2 * 3600 * kTicksPerSecond, {0, 0, 1}, scan));
}

}  // namespace
}  // namespace evermap::temporal
