// The walk along each strand after fuzziness, from the root out, for the kernels that bind
// strandRestLengths and the head distance grid (head_sdf.glsl, included before).
//
// The head (push.collide): every control point is pushed out of it before the next one is formed,
// so a strand whose carried offsets take it into the head (an imitator on the inside of a wisp that
// lies against the skull) goes round it instead; its render points then start outside, and none is
// pushed out from deep inside (which can throw a point through a thin part of the head). Explicit
// (imported) strands keep their exact points at rest and are pushed only while their lengths are
// kept.
//
// The lengths (HS_LENGTHS): real hair does not stretch, but offsets carried in the frames of a
// bending skeleton lengthen the outside of the bend, and a skeleton rebuilt from masses and detail
// vectors is not the length it was drawn. So the hairstyle is formed once at rest with
// kLengthsRecord (each segment's length written), and from then on kLengthsKeep puts every point
// back at its recorded distance from the point before it, along the line from that point to where
// the wisp (and the head) put it (follow the leader): directions stay what the wisp makes them, only
// the distances are restored, and each strand is exactly as long as at rest.
//
// Both at once: a point put back at its length can fall into the head again (the line from the
// point before it cuts through the head: across the lips, the nose, an ear). Such a point is turned
// about the point before it, keeping its length, until it is outside: Newton steps to the margin
// along the head's gradient projected onto the sphere of its length (each at most half a segment
// of arc, the slope taken as at least kKeptMinSlope), up to kKeptRounds of them. A point still
// inside after them (caught in a hollow) goes straight out of the head from the point before it,
// at its length; only where that too is inside (a thin part) is it pushed out, off its length. Points left inside became render points that the render collision had to push out from
// deep in a thin part of the head, where it could fail (the soak, docs/performance.md).
#ifndef HAIRSKETCH_STRAND_LENGTHS_GLSL
#define HAIRSKETCH_STRAND_LENGTHS_GLSL

// The lengths' mode: a kernel that specializes it defines HS_LENGTHS as its constant; otherwise the
// push constant's.
#ifndef HS_LENGTHS
#define HS_LENGTHS push.lengths
#endif

// A direction perpendicular to the unit vector r.
vec3 perpendicularTo(vec3 r) { return normalize(cross(r, abs(r.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0))); }

// The point `rest` from `previous` toward `toward`, turned about `previous` until it lies outside
// the head by `margin` (see above). Each stage takes its samples in one loop, one sample an
// iteration: the turns at `kept`, then (caught in a hollow) the point before it and the point
// straight out from it, then the push of `kept` out of the head. lavapipe runs the body of every
// branch, taken or not, but leaves a loop once its last lane has, so a point its first sample
// finds outside costs that one sample, not the four that a call per stage would take. `sampled`:
// the distance the last sample found at the point returned (kHeadUnknownDistance if none did).
vec3 keptOutside(vec3 previous, vec3 toward, float rest, out float sampled) {
  const uint kAtPrevious = kKeptRounds;      // the sample at the point before
  const uint kAtOutward = kKeptRounds + 1u;  // the sample straight out from it
  const uint kPushing = kKeptRounds + 2u;    // pushOutOfHead(kept), from here on
  vec3 r = normalize(toward - previous);
  vec3 kept = previous + rest * r;
  vec3 at = kept; // where this iteration samples
  vec3 outward = kept;
  HeadPush pushed = headPushFrom(kept);
  sampled = kHeadUnknownDistance;
  for (uint stage = 0u; stage < kPushing + uint(kHeadPushIterations + kHeadRescueIterations); ++stage) {
    vec3 g;
    float distance = headDistanceAndGradient(at, g);
    if (stage < kKeptRounds) {
      float depth = push.margin - distance;
      if (depth <= 0.0) {
        sampled = distance; // at `kept`
        return kept;
      }
      vec3 t = g - dot(g, r) * r;
      float slope = length(t);
      vec3 along = slope > 1e-3 ? t / slope : perpendicularTo(r);
      // Aimed 1e-4 of a cell past the margin (as pushOutOfHead), so a step that lands ends the turn.
      float arc = min((depth + 1e-4 * sdfGrid.cellSize.x) / max(slope, kKeptMinSlope), 0.5 * rest);
      r = normalize(kept + arc * along - previous);
      kept = previous + rest * r;
      at = stage + 1u < kKeptRounds ? kept : previous;
    } else if (stage == kAtPrevious) {
      // Caught in a hollow of the head (a nostril, the corner of the mouth), where every nearby
      // turn ends inside: straight out of the head from the point before it, at its length.
      outward = dot(g, g) > 0.0 ? previous + rest * normalize(g) : kept;
      at = outward;
    } else if (stage == kAtOutward) {
      if (distance >= push.margin) {
        sampled = distance; // at `outward`
        return outward;
      }
      pushed = headPushFrom(kept);
      at = kept;
    } else {
      if (!headPushStep(pushed, int(stage - kPushing), distance, g, push.margin)) {
        sampled = distance; // at pushed.p
        return pushed.p;
      }
      at = pushed.p;
    }
  }
  return pushed.p;
}

// Point `index` (a strand point after the root) as the walk makes it, given the point before it
// as already walked; `sampled` is the head's distance the walk last sampled at the point it
// returns (kHeadUnknownDistance where it sampled none there).
vec3 keptLength(vec3 point, vec3 previous, uint index, bool explicitStrand, out float sampled) {
  sampled = kHeadUnknownDistance;
  // A strand collapsed on its root (key frames: not drawn at this key) stays there.
  bool collapsed = point == previous;
  bool collide = push.collide != 0u && !collapsed && (!explicitStrand || HS_LENGTHS == kLengthsKeep);
  float pushedDistance = kHeadUnknownDistance;
  if (collide) point = pushOutOfHeadAt(point, push.margin, pushedDistance);
  if (HS_LENGTHS == kLengthsRecord) strandRestLengths[index] = distance(point, previous);
  if (HS_LENGTHS != kLengthsKeep) {
    sampled = pushedDistance;
    return point;
  }
  vec3 d = point - previous;
  if (!(dot(d, d) > 0.0)) {
    sampled = pushedDistance;
    return point;
  }
  if (collide) return keptOutside(previous, point, strandRestLengths[index], sampled);
  return previous + d * (strandRestLengths[index] / length(d));
}

vec3 keptLength(vec3 point, vec3 previous, uint index, bool explicitStrand) {
  float unused;
  return keptLength(point, previous, index, explicitStrand, unused);
}

#endif
