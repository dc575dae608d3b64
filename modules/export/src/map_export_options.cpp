// The export options' rules, declared once (core/option_table.h). They have
// no INI section; the tables drive Validate().
#include "evermap/core/option_table.h"
#include "evermap/export/map_export.h"

namespace evermap::exporting {
namespace {

using config::Range;

const config::OptionTable<SceneExportOptions>& SceneTable() {
  using O = SceneExportOptions;
  static const config::OptionTable<O> table = {
      config::Number("sphere_radius_m", &O::sphere_radius_m, Range::OpenClosed(0, 100)),
      config::Number("camera_height_m", &O::camera_height_m, Range::Closed(-100, 100)),
      config::Number("node_size_m", &O::node_size_m, Range::OpenClosed(0, 100)),
      config::Flag("include_stm", &O::include_stm),
      config::Number("point_size_px", &O::point_size_px, Range::OpenClosed(0, 100)),
  };
  return table;
}

const config::OptionTable<TopViewOptions>& TopViewTable() {
  using O = TopViewOptions;
  static const config::OptionTable<O> table = {
      config::Number("pixels_per_m", &O::pixels_per_m, Range::OpenClosed(0, 10000)),
      config::Integer("margin_px", &O::margin_px, Range::Closed(0, 1000)),
      config::Integer("max_size_px", &O::max_size_px, Range::Closed(64, 32768)),
  };
  return table;
}

}  // namespace

std::optional<std::string> SceneExportOptions::Validate() const {
  return config::ValidateOptions(*this, SceneTable()).Error();
}

std::optional<std::string> TopViewOptions::Validate() const {
  return config::ValidateOptions(*this, TopViewTable()).Error();
}

}  // namespace evermap::exporting
