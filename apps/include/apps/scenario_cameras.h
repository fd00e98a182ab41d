#pragma once
// The cameras a scenario's pictures may name: the renderer's (world, chase,
// top, stereo_left, stereo_right) and the scenario's own `cameras:`.
#include <string>
#include <vector>

#include "render/camera.h"
#include "sim/scenario.h"
#include "sim/world.h"

namespace apps {

// Every name, the renderer's first, for messages.
std::vector<std::string> camera_names_of(const sim::Scenario& scenario);

// The camera `name` for the world now; `focus` frames the renderer's `world`
// and `top`. @throws std::invalid_argument for a name neither has.
render::CameraSpec camera_for(const std::string& name, const sim::Scenario& scenario, const sim::World& world,
                              const render::Bounds& focus);

// Its image size (pixels): the scenario camera's, else `width` x `height`.
std::pair<int, int> camera_size(const std::string& name, const sim::Scenario& scenario, int width, int height);

// A scenario camera named like one of the renderer's, or a picture naming
// a camera neither has. @throws config::LoadError with the file, line and field.
void check_cameras(const sim::Scenario& scenario);

}  // namespace apps
