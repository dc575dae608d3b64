// The vision module's angle helpers are core's (evermap/core/angles.h).
#pragma once

#include "evermap/core/angles.h"

namespace evermap::vision {

using evermap::DegToRad;
using evermap::RadToDeg;
using evermap::WrapToPi;

}  // namespace evermap::vision
