#include "environment_sensors.h"

#include "evermap/sim/environment.h"
#include "observation_builder.h"

namespace evermap::sim::detail {

mrpt::obs::CObservationImage::Ptr RenderPanoramaObservation(const Renderer& renderer, const Pose2& pose,
                                                            Ticks t, const PanoramaOptions& o) {
  const cv::Mat image = renderer.RenderPanorama(MountPose(pose, 0.0, o.mount_height_m), o.Camera());
  return MakePanorama(image, t, o);
}

mrpt::obs::CObservation3DRangeScan::Ptr RenderRgbdObservation(const Renderer& renderer, const Pose2& pose,
                                                              Ticks t, const RgbdOptions& o,
                                                              std::mt19937_64& rng) {
  const RgbdFrame frame =
      renderer.RenderRgbd(MountPose(pose, o.mount_x_m, o.mount_height_m), o.camera, o.max_range_m);
  return MakeRgbd(frame, t, o, rng);
}

}  // namespace evermap::sim::detail
