// Draws display lists with legacy (compatibility-profile) GL into the current context:
// immediate mode, pixel coordinates, no blending or antialiasing, so every pixel is
// exactly one of the display's colours (the pixel tests rely on it).
#pragma once

#include <vector>

#include "render/display.h"

namespace dyadsim::render {

// Draws a whole width × height frame: each list clipped to its panel, in order. Pixels
// outside every panel have the first list's background (black if there is none).
void paint(const std::vector<DisplayList>& panels, int width, int height);

}  // namespace dyadsim::render
