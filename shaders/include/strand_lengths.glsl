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
// The lengths (push.lengths): real hair does not stretch, but offsets carried in the frames of a
// bending skeleton lengthen the outside of the bend, and a skeleton rebuilt from masses and detail
// vectors is not the length it was drawn. So the hairstyle is formed once at rest with
// kLengthsRecord (each segment's length written), and from then on kLengthsKeep puts every point
// back at its recorded distance from the point before it, along the line from that point to where
// the wisp (and the head) put it (follow the leader): directions stay what the wisp makes them, only
// the distances are restored, and each strand is exactly as long as at rest.
#ifndef HAIRSKETCH_STRAND_LENGTHS_GLSL
#define HAIRSKETCH_STRAND_LENGTHS_GLSL

// Point `index` (a strand point after the root) as the walk makes it, given the point before it
// as already walked.
vec3 keptLength(vec3 point, vec3 previous, uint index, bool explicitStrand) {
  // A strand collapsed on its root (key frames: not drawn at this key) stays there.
  bool collapsed = point == previous;
  if (push.collide != 0u && !collapsed && (!explicitStrand || push.lengths == kLengthsKeep))
    point = pushOutOfHead(point, push.margin);
  if (push.lengths == kLengthsRecord) strandRestLengths[index] = distance(point, previous);
  if (push.lengths != kLengthsKeep) return point;
  vec3 d = point - previous;
  float len = length(d);
  return len > 0.0 ? previous + d * (strandRestLengths[index] / len) : point;
}

#endif
