// The built-in demo hairstyle: the scene the program opens with when given none. Its wisps are raw
// pen strokes, so loading it goes through the same capture path (root on the patch, lifting,
// loop-to-helix, pressure and tilt to style) as an artist's pen does.
#pragma once

#include "Scene.h"

namespace hs::compute {

// The built-in head with a sketched hairstyle: fringe swept over the forehead, top hair combed back,
// sides falling over the ears, back falling to the neck; straight, wavy and curled wisps (curls are
// loops in the stroke), pressure constant, rising or falling along a stroke, some wisps fuzzy.
// Deterministic: the same scene, bit for bit, on every call and with every standard library.
Scene makeDemoScene();

} // namespace hs::compute
