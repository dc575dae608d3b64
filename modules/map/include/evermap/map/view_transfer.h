// Transferring a view into a node's frame (Dayoub et al. §3, temporal
// calibration: features are transferred with the estimated relative
// rotation). For a ground robot the rotation is a yaw: bearing b of the view
// becomes Rz(yaw) b in the node frame, its pixel is recomputed with
// EquirectCamera::BearingToPixel (the column shifts, the row stays) and its
// descriptor is kept (upright descriptors do not depend on azimuth).
#pragma once

#include "evermap/vision/spherical_view.h"

namespace evermap::map {

// `yaw_rad` is the view's rotation relative to the node (EstimateRelativePose
// with the node as reference). Features whose rotated bearing leaves the
// camera's elevation band (only possible through rounding) are dropped.
vision::SphericalView RotateViewIntoNodeFrame(const vision::SphericalView& view, double yaw_rad);

}  // namespace evermap::map
