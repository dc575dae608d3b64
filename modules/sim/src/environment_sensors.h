// Rendering a camera of the rig into an MRPT observation (shared by the
// recorders and the navigation interface). Private to the sim module.
#pragma once

#include <random>

#include <mrpt/obs/CObservation3DRangeScan.h>
#include <mrpt/obs/CObservationImage.h>

#include "evermap/core/time.h"
#include "evermap/sim/odometry_noise.h"
#include "evermap/sim/renderer.h"
#include "evermap/sim/rig_options.h"

namespace evermap::sim::detail {

mrpt::obs::CObservationImage::Ptr RenderPanoramaObservation(const Renderer& renderer, const Pose2& pose,
                                                            Ticks t, const PanoramaOptions& o);
mrpt::obs::CObservation3DRangeScan::Ptr RenderRgbdObservation(const Renderer& renderer, const Pose2& pose,
                                                              Ticks t, const RgbdOptions& o,
                                                              std::mt19937_64& rng);

}  // namespace evermap::sim::detail
