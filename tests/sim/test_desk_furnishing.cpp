// The two desk blocks are laid out point-symmetrically about the floor's
// centre, and so are the places desk_north and desk_south. What stands on and
// under each desk comes from the layout seed, so at night, with everyone gone
// and every chair pushed in, the RGB-D camera at one desk place must still see
// a different room from the one at the other: otherwise no map, static or
// spectral, could tell the two places apart.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>

#include "evermap/sim/environment.h"
#include "evermap/sim/renderer.h"
#include "evermap/sim/rig_options.h"
#include "test_world_util.h"

namespace evermap::sim {
namespace {

using testing::Edit;
using testing::OfficeText;

// The RGB-D camera as mounted by default (the values ini/sim.ini ships):
// 58 deg, 320 x 240, 1.0 m above the floor, 0.12 m ahead, 5 m range.
const RgbdOptions kRgbd;

const Place& PlaceNamed(const World& w, const std::string& name) {
  for (const Place& p : w.places()) {
    if (p.name == name) return p;
  }
  throw std::runtime_error("no place " + name);
}

cv::Mat Depth(const Renderer& renderer, const Place& p) {
  const Eigen::Isometry3d camera =
      MountPose({p.xy.x(), p.xy.y(), p.yaw}, kRgbd.mount_x_m, kRgbd.mount_height_m);
  return renderer.RenderRgbd(camera, kRgbd.camera, kRgbd.max_range_m).depth;
}

// Fraction of pixels whose depth differs by more than 10 cm (a return in one
// view and none in the other counts) between the two desk places at 03:00.
double NightDepthDifference(const World& w) {
  const Renderer renderer(w.SceneAt(w.TimeOnDay(3, 3.0)));
  const cv::Mat a = Depth(renderer, PlaceNamed(w, "desk_north"));
  const cv::Mat b = Depth(renderer, PlaceNamed(w, "desk_south"));
  int differ = 0;
  for (int v = 0; v < a.rows; ++v) {
    for (int u = 0; u < a.cols; ++u) {
      const float da = a.at<float>(v, u), db = b.at<float>(v, u);
      if ((da > 0) != (db > 0) || std::abs(da - db) > 0.1f) ++differ;
    }
  }
  return static_cast<double>(differ) / static_cast<double>(a.total());
}

World OfficeWithSeed(int seed) {
  return World::FromString(Edit(OfficeText(), "seed", "seed = " + std::to_string(seed)), "office");
}

TEST(DeskFurnishing, DeskPlacesLookDifferentAtNight) {
  // The shipped world, and a set of other layout seeds of which at most one
  // may by chance furnish the central desks alike (pedestal sides and corner
  // items: about 1 in 20 seeds).
  EXPECT_GT(NightDepthDifference(World::Load(testing::OfficePath().string())), 0.02);
  // (Before the desks were furnished per seed, 0-0.6 % of the pixels
  // differed for every seed: only a pile of books here and there.)
  int alike = 0;
  std::string fractions;
  for (int seed = 1; seed <= 10; ++seed) {
    const double f = NightDepthDifference(OfficeWithSeed(seed));
    if (f <= 0.02) ++alike;
    fractions += " " + std::to_string(seed) + ":" + std::to_string(f);
  }
  EXPECT_LE(alike, 1) << "seed:fraction" << fractions;
}

TEST(DeskFurnishing, SameSeedSameDesksOtherSeedOtherDesks) {
  const World a = OfficeWithSeed(7), b = OfficeWithSeed(7), c = OfficeWithSeed(8);
  const Ticks t = a.TimeOnDay(3, 3.0);
  const cv::Mat da = Depth(Renderer(a.SceneAt(t)), PlaceNamed(a, "desk_north"));
  const cv::Mat db = Depth(Renderer(b.SceneAt(t)), PlaceNamed(b, "desk_north"));
  const cv::Mat dc = Depth(Renderer(c.SceneAt(t)), PlaceNamed(c, "desk_north"));
  EXPECT_EQ(cv::norm(da, db, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(da, dc, cv::NORM_INF), 0.1);
}

}  // namespace
}  // namespace evermap::sim
