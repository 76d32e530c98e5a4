// The built-in demo hairstyle: the scene the program opens with when given none. Its wisps are raw
// pen strokes, so loading it goes through the same capture path (root on the patch, lifting,
// loop-to-helix, pressure and tilt to style) as an artist's pen does.
#pragma once

#include "Scene.h"

namespace hs::compute {

// The built-in head with a sketched hairstyle: shoulder-length, mostly wavy hair from a side
// parting, a short fringe swept to the right that ends above the eyebrows or at the temple, the
// top combed over the sides and back behind the ears, a few curls at the sides and the back;
// straight, wavy and curled wisps (curls are loops in the stroke), pressure constant, rising or
// falling along a stroke, a few wisps slightly fuzzy. About 150 wisps, 15,000 strands.
// Deterministic: the same scene, bit for bit, on every call and with every standard library.
Scene makeDemoScene();

// The demo's key-frame animation (§4.2): key 0 is the demo hairstyle; key 1 re-sketches only the
// fringe, swept to the left; key 2 lets the hair grow longer; key 3 is a new hairstyle, everything
// combed back off the face. Pure key frames, with the drag noise; deterministic like the demo.
Scene makeDemoKeyFrameScene();

} // namespace hs::compute
