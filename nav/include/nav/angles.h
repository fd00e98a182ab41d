#pragma once
#include "drivers/pose2d.h"

namespace nav {

// The planners' angle wrap, [-pi, pi): the project's one copy is drivers'.
using drivers::wrap_angle;

}  // namespace nav
