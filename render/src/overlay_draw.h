#pragma once
#include "render/overlays.h"

namespace render {

// Draws the overlays into the current GL context, whose matrices already
// hold the camera's view (world frame in the modelview).
void draw_overlays(const Overlays& overlays);

}  // namespace render
