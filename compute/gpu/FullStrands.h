// Full-strand mode (beyond the paper, for high-strand-count studies): every strand is simulated,
// not only the skeletons. The hairstyle is formed once on the GPU at rest; every formed strand
// then becomes a wisp of its own (one strand, its formed control points, its own width), so the
// same dynamics (with its reconstruction of control points) and formation passes animate all of them.
#pragma once

#include "PreparedScene.h"

namespace hs::engine {
class Context;
}

namespace hs::compute {

// The same scene with one wisp per formed strand of `prepared` (whose head, patch, distance field
// and force strokes it takes over). Reads the formed control points back once, at setup; never
// per frame.
PreparedScene expandToFullStrands(const engine::Context& context, PreparedScene&& prepared, const Scene& scene);

} // namespace hs::compute
