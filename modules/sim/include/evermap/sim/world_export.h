// Inspection exports of the simulated world (GUI-free): an MRPT 3D scene
// (open with SceneViewer3D) and a top-view floor plan with the places and
// the route drawn.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "evermap/sim/scene.h"
#include "evermap/sim/world.h"

namespace evermap::sim {

// Serialised mrpt::opengl::COpenGLScene of `scene` (boxes in their albedo
// colours, ceiling left out so the view from above is open), with the route
// loop and the places as labelled markers. Write with WriteFileAtomically.
std::vector<std::uint8_t> EncodeScene3D(const World& world, const Scene& scene);

// Floor plan, `pixels_per_m` per metre, x to the right and y up: every box
// reaching above the floor seen from above in its albedo, the route loop with
// numbered nodes, the places as named markers. CV_8UC3 BGR.
cv::Mat DrawFloorPlan(const World& world, const Scene& scene, double pixels_per_m = 40.0);

}  // namespace evermap::sim
