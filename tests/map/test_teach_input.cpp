// Teach's input checks: no keyframes or stamps out of order are data errors,
// invalid options a config error.
#include <gtest/gtest.h>

#include <vector>

#include "evermap/core/error.h"
#include "evermap/map/teach.h"

namespace evermap::map {
namespace {

TEST(Teach, RejectsBadInput) {
  const PipelineOptions o;
  EXPECT_THROW(Teach({}, o), DataError);
  std::vector<Keyframe> k(2);
  k[0].stamp = 10;
  k[1].stamp = 5;
  EXPECT_THROW(Teach(k, o), DataError);
  PipelineOptions bad;
  bad.teach.node_spacing_m = -1;
  k[1].stamp = 20;
  EXPECT_THROW(Teach(k, bad), ConfigError);
}

}  // namespace
}  // namespace evermap::map
