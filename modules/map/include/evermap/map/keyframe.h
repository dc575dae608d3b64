// A keyframe: what the pipelines take from a run - one panorama's features
// with its stamp and the odometry pose at that time. Adapters at the edge
// (app/map_input.h) build keyframes from rawlogs; the algorithms never see
// sensor observations.
#pragma once

#include "evermap/core/pose2d.h"
#include "evermap/core/time.h"
#include "evermap/vision/spherical_view.h"

namespace evermap::map {

struct Keyframe {
  Ticks stamp = 0;
  Pose2D odometry;  // odometry pose when the panorama was taken (odometry frame)
  vision::SphericalView view;
};

}  // namespace evermap::map
