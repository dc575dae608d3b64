// Inspection exports of the simulated world at one instant (GUI-free): an
// MRPT `.3Dscene` (SceneViewer3D) and a top-view floor plan PNG with the
// places and the route drawn. Files are written atomically
// (core/atomic_file.h). MRPT and OpenCV stay inside the implementation files.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "evermap/sim/scene.h"
#include "evermap/sim/world.h"

namespace evermap::exporting {

// ---- .3Dscene ------------------------------------------------------------------
// `scene`'s boxes in their albedo colours, named by their object
// (World::ObjectName), ceiling boxes (bottom above 2.5 m) left out so the view
// from above is open; then the route loop (red lines, "route" unnamed) and
// per place a blue 0.24 m cube with the place name as a text label.
std::vector<uint8_t> EncodeWorldScene(const sim::World& world, const sim::Scene& scene);
void WriteWorldScene(const sim::World& world, const sim::Scene& scene, const std::string& path);

// ---- floor plan PNG ---------------------------------------------------------------
// `pixels_per_m` per metre over the floor plus 0.5 m, x to the right and y
// up: every non-ceiling box reaching above the floor, seen from above in its
// albedo (lower boxes drawn first), the route loop with numbered nodes, the
// places as named markers with their heading.
std::vector<uint8_t> RenderFloorPlanPng(const sim::World& world, const sim::Scene& scene,
                                        double pixels_per_m = 40.0);
void WriteFloorPlanPng(const sim::World& world, const sim::Scene& scene, const std::string& path,
                       double pixels_per_m = 40.0);

}  // namespace evermap::exporting
