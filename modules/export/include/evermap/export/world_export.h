// Inspection exports of the simulated world at one instant (GUI-free): an
// MRPT `.3Dscene` (SceneViewer3D) and a top-view floor plan PNG with the
// places and the route drawn. Files are written atomically
// (core/atomic_file.h). MRPT and OpenCV stay inside the implementation files.
#pragma once

#include <array>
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

// ---- paths over the floor plan ------------------------------------------------------
// A path to draw over the floor plan: world-frame points in order, an RGB
// colour, a line width in pixels and a legend label.
struct PlanPath {
  std::vector<Eigen::Vector2d> points;
  std::array<uint8_t, 3> rgb = {200, 30, 30};
  int thickness = 2;
  std::string label;
  bool mark_end = true;  // a filled dot at the last point
};
// The floor plan of RenderFloorPlanPng with `paths` drawn on top in order
// and a legend band (one line sample per labelled path) under it, plus an
// optional `title` in the band.
std::vector<uint8_t> RenderPathsPng(const sim::World& world, const sim::Scene& scene,
                                    const std::vector<PlanPath>& paths, const std::string& title = "",
                                    double pixels_per_m = 40.0);
void WritePathsPng(const sim::World& world, const sim::Scene& scene, const std::vector<PlanPath>& paths,
                   const std::string& path, const std::string& title = "", double pixels_per_m = 40.0);

}  // namespace evermap::exporting
