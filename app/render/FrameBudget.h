// The window's frame budget: the strand level of detail (HairRenderer::setLevel) that holds a
// target frame rate, chosen from the frame times measured. While the picture changes every frame
// (playback, orbiting, a stroke being drawn) the level follows the time a frame took: down at
// once when a frame ran over, up gently when it had time to spare. Once nothing moves it doubles
// the level every frame, back to full density (progressive refinement).
#pragma once

namespace hs::app {

class FrameBudget {
public:
  // `fps` in (0, 1000]; throws std::invalid_argument naming it otherwise.
  explicit FrameBudget(double fps);

  double targetMs() const { return mTargetMs; }
  // The level for the next frame, after one at `level` took `frameMs`; `moving`: the picture
  // changes every frame.
  float next(float level, double frameMs, bool moving) const;

  static constexpr float kLowest = 1.0f / 64.0f; // every wisp's skeleton and a few imitators

private:
  double mTargetMs;
};

} // namespace hs::app
