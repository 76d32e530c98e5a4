#version 460
#extension GL_GOOGLE_include_directive : require
// One strand formed in one pass (§3.5): its control points (imitator offsets, then fuzziness), the
// centripetal Catmull-Rom expansion into render points and the head collision of those points,
// with each render point written once. The same arithmetic, in the same order, as the separate
// kernels imitator_offsets.comp -> fuzziness.comp -> spline_expand.comp -> head_collision.comp
// (read them for the why of each step); only the round trips through memory are gone. The strand
// walks its control points with a window of four (p0..p3) in scalars: no local array indexed in a
// loop (../shared/LAVAPIPE.md). An explicit (imported) strand (kExplicitStrands) places each of its own points from its
// stored offset in the frame of the skeleton control point it follows (imitator_offsets.comp), is
// never fuzzed, and is walked only while its lengths are kept (strand_lengths.glsl).
//
// The walk along the strand (strand_lengths.glsl): each control point after the root is pushed out
// of the head and its segment's length recorded or kept as the window reaches it, so the window and
// the spline see the walked points.
//
// The roots (kPlaceRoots, when they moved: key frames, or were never placed): each strand
// places its own on the scalp patch (spiral_roots.glsl) and writes it, and places its skeleton's
// root the same way for its offset, so no pass before this one is needed for them. Otherwise
// both are read from the roots placed before (as texels).
//
// Head collision (push.collide == kCollideEverything) leaves every render point but the root where
// a push of its own out of the head would (the reference pushes each: CollisionReference.cpp), but
// pushes only those that may be inside: not a control point the walk found outside, not a point
// the slope bound clears from its segment's walked ends. Those left are pushed together, one loop
// per segment (emitSegment). kCollideControlPoints leaves the render points where the spline
// through the walked control points puts them.
#define HS_KERNEL_BUFFERS HS_STRAND_FORMATION_BUFFERS
#include "formation_bindings.glsl"

// 1 when the layout has explicit strands (StrandFormationPass): without them their path is
// compiled out, so formed strands pay nothing for it.
layout(constant_id = 1) const uint kExplicitStrands = 0u;
// 1 to place (and write) each strand's root on the patch, 0 to read the roots placed before: a
// specialization (StrandFormationPass builds both), since lavapipe runs a branch's body whether
// the branch is taken or not.
layout(constant_id = 2) const uint kPlaceRoots = 1u;
// What the walk does with the segments' lengths (kLengthsFree, kLengthsRecord, kLengthsKeep; the
// push's `lengths` is the same): a specialization, so that the key frames and the hairstyle at rest,
// which keep no lengths, pay nothing for the turns that keeping them takes.
layout(constant_id = 3) const uint kLengths = 0u; // kLengthsFree
#define HS_LENGTHS kLengths
#include "catmull_rom.glsl"
#include "hash.glsl"
#include "head_sdf.glsl"
#include "scalp_patch.glsl"
#include "spiral_roots.glsl"
#include "strand_lengths.glsl"
#include "strand_streams.glsl"

// What every control point of the strand shares: the wisp's skeleton, the strand's offset from the
// skeleton root in the root frame, its width taper and its fuzziness stream.
struct StrandFrame {
  uint first;        // the wisp's first control point
  uint count;        // the strand's control points (the wisp's, or an explicit strand's own)
  uint skeletonCount; // the wisp's control points
  bool explicitStrand;
  uint firstPoint;   // the strand's first strand point (an explicit strand's offsets)
  vec3 rootPosition;
  float alongNormal;
  float alongBinormal;
  float alongTangent;
  float rootCloseness;
  float invLast;
  float thicknessRoot;
  float thicknessTip;
  float thicknessScale;
  float fuzzinessRadius;
  bool fuzzy;        // an imitator: perturbed inside its fuzziness spheres
  WispGpu wisp;      // its seeds (strand_streams.glsl)
  uint imitatorIndex;
  float lengthScale; // growing out of or shrinking into its root between two keys (WispGpu.partialFrom), else 1
};

// The skeleton and the frames are read as vec4 texels (gathered for 8 invocations at once on
// lavapipe): a ControlPointGpu is 2 (position; closeness, fuzziness), a FrameGpu 3 (tangent,
// normal, binormal).
float closenessAt(uint point) { return texelFetch(controlPoints, int(2u * point) + 1).x; }

// Control point j of an explicit strand: its offset in the frame of the skeleton point it follows.
vec3 explicitPoint(StrandFrame s, uint j) {
  vec4 o = texelFetch(explicitOffsets, int(s.firstPoint + j));
  uint k = s.first + min(uint(o.w), s.skeletonCount - 1u);
  int frame = int(3u * k);
  vec3 carried = o.x * texelFetch(frames, frame + 1).xyz + o.y * texelFetch(frames, frame + 2).xyz +
                 o.z * texelFetch(frames, frame).xyz;
  return j == 0u ? s.rootPosition : texelFetch(controlPoints, int(2u * k)).xyz + carried;
}

// Control point j of the strand: imitator_offsets.comp, then fuzziness.comp.
vec4 strandPoint(StrandFrame s, uint j) {
  float width = mix(s.thicknessRoot, s.thicknessTip, float(j) * s.invLast) * s.thicknessScale;
  if (s.explicitStrand) {
    vec3 position = explicitPoint(s, j);
    return vec4(s.rootPosition + s.lengthScale * (position - s.rootPosition), width);
  }
  int cp = int(2u * (s.first + j)), frame = int(3u * (s.first + j));
  vec3 skeleton = texelFetch(controlPoints, cp).xyz;
  vec2 style = texelFetch(controlPoints, cp + 1).xy; // closeness, fuzziness
  vec3 tangent = texelFetch(frames, frame).xyz;
  vec3 normal = texelFetch(frames, frame + 1).xyz;
  vec3 binormal = texelFetch(frames, frame + 2).xyz;
  float spread = s.rootCloseness > 0.0 ? style.x / s.rootCloseness : 1.0;
  vec3 carried = s.alongNormal * normal + s.alongBinormal * binormal + s.alongTangent * tangent;
  vec3 position = j == 0u ? s.rootPosition : skeleton + spread * carried;
  float fuzziness = style.y;
  if (s.fuzzy && j > 0u && fuzziness > 0.0)
    position += (fuzziness * s.fuzzinessRadius) * fuzzOffsetOf(s.wisp, s.imitatorIndex, j);
  position = s.rootPosition + s.lengthScale * (position - s.rootPosition);
  return vec4(position, width);
}

// Control point j > 0 of the strand after the walk (out of the head, lengths), given point j - 1 as
// walked; `sampled` is the head's distance the walk found there (kHeadUnknownDistance: none).
vec4 keptPoint(StrandFrame s, uint j, vec3 previous, uint firstPoint, out float sampled) {
  vec4 point = strandPoint(s, j);
  return vec4(keptLength(point.xyz, previous, firstPoint + j, s.explicitStrand, sampled), point.w);
}

// Render point m of the segment from q1 to q2: control point q1 itself for m = 0.
vec4 segmentPoint(CubicSegment segment, vec4 q1, vec4 q2, uint m, uint samples) {
  float f = float(m) / float(samples);
  return m == 0u ? q1 : vec4(pointOn(segment, f), mix(q1.w, q2.w, f));
}

// The head collision of a segment's render points: the points of `pending` (bit m: point m) pushed
// out of the head one after another in one loop, each exactly as pushOutOfHead would (the same
// samples and steps), and written again. lavapipe leaves a loop once its last lane has, but runs a
// loop's first iteration and every branch's body whatever the lanes need: one loop over the points
// that need it costs the group of 8 strands the pushes the busiest of them needs, where a push per
// point cost every point a sample.
void pushPending(uint base, uint pending, CubicSegment segment, vec4 q1, vec4 q2, uint samples) {
  HeadPush s = headPushFrom(segmentPoint(segment, q1, q2, uint(max(findLSB(pending), 0)), samples).xyz);
  int iteration = 0;
  while (pending != 0u) {
    vec3 g;
    float d = headDistanceAndGradient(s.p, g);
    bool moved = headPushStep(s, iteration, d, g, push.margin);
    ++iteration;
    if (!moved || iteration == kHeadPushIterations + kHeadRescueIterations) {
      uint m = uint(findLSB(pending));
      renderPoints[base + m] = vec4(s.p, segmentPoint(segment, q1, q2, m, samples).w);
      pending &= pending - 1u;
      s = headPushFrom(segmentPoint(segment, q1, q2, uint(max(findLSB(pending), 0)), samples).xyz);
      iteration = 0;
    }
  }
}

// Writes the segment's render points from `base` as the spline puts them, then pushes out of the
// head (with `collide`) those it may hold: not control point q1 when the walk's sample there
// (head1) found it outside (nor the root: `pushFirst` false), not a point that the slope bound
// (GridGpu.cellSize.w, HeadDistanceField::slopeBound) puts outside from either end,
//   d(p) >= d(end) - slopeBound * |p - end| >= margin,
// since pushOutOfHead returns such a point as it is. So every render point ends as a push of its
// own would leave it.
void emitSegment(uint base, CubicSegment segment, vec4 q1, vec4 q2, float head1, float head2, uint samples,
                 bool pushFirst, bool collide) {
  float slope = sdfGrid.cellSize.w;
  uint pending = 0u;
  for (uint m = 0u; m < samples; ++m) {
    vec4 p = segmentPoint(segment, q1, q2, m, samples);
    renderPoints[base + m] = p;
    float bound = max(head1 - slope * distance(p.xyz, q1.xyz), head2 - slope * distance(p.xyz, q2.xyz));
    bool mayBeInside = m == 0u ? pushFirst && head1 < push.margin : bound < push.margin;
    if (collide && mayBeInside) pending |= 1u << m;
  }
  pushPending(base, pending, segment, q1, q2, samples);
}

void main() {
  if (gl_GlobalInvocationID.x >= push.count) return;
  // At a level of detail, the strands it draws: a prefix of the level order.
  uint index = push.levelOrder != 0u ? strandLevelOrder[gl_GlobalInvocationID.x] : gl_GlobalInvocationID.x;
  StrandGpu strand = strands[index];
  WispGpu wisp = wisps[strand.wisp];

  StrandFrame s;
  s.first = wisp.firstControlPoint;
  s.skeletonCount = wisp.controlPointCount;
  s.explicitStrand = kExplicitStrands != 0u && (strand.flags & kStrandExplicit) != 0u;
  s.count = s.explicitStrand ? strand.pointCount : wisp.controlPointCount;
  s.firstPoint = strand.firstPoint;
  s.rootCloseness = closenessAt(s.first);
  vec3 skeletonRoot;
  if (kPlaceRoots != 0u) {
    StrandRootGpu root = spiralRoot(wisp, strand.imitatorIndex, s.rootCloseness, s.explicitStrand);
    if (s.explicitStrand) root.position.xyz = texelFetch(explicitOffsets, int(strand.firstPoint)).xyz;
    roots[index] = root;
    s.rootPosition = root.position.xyz;
    skeletonRoot = spiralRoot(wisp, 0u, s.rootCloseness, false).position.xyz;
  } else { // a StrandRootGpu is 3 texels, its position first
    s.rootPosition = texelFetch(rootTexels, int(3u * index)).xyz;
    skeletonRoot = texelFetch(rootTexels, int(3u * wisp.firstStrand)).xyz;
  }
  vec3 offset = s.rootPosition - skeletonRoot;
  int rootFrame = int(3u * s.first);
  s.alongNormal = dot(offset, texelFetch(frames, rootFrame + 1).xyz);
  s.alongBinormal = dot(offset, texelFetch(frames, rootFrame + 2).xyz);
  s.alongTangent = dot(offset, texelFetch(frames, rootFrame).xyz);
  s.invLast = s.count > 1u ? 1.0 / float(s.count - 1u) : 0.0;
  s.thicknessRoot = wisp.thicknessRoot;
  s.thicknessTip = wisp.thicknessTip;
  s.thicknessScale = s.explicitStrand ? strand.thicknessScale : widthScaleOf(wisp, strand);
  s.fuzzinessRadius = wisp.fuzzinessRadius;
  s.fuzzy = strand.imitatorIndex != 0u && !s.explicitStrand;
  s.wisp = wisp;
  s.imitatorIndex = strand.imitatorIndex;
  bool partial = wisp.partialFrom != 0u && strand.imitatorIndex >= wisp.partialFrom;
  s.lengthScale = partial ? wisp.partialScale : 1.0;

  uint samples = wisp.samplesPerSegment;
  uint out0 = strand.firstRenderPoint;
  bool collide = push.collide == kCollideEverything;

  // The window: q1 = point k, q2 = point k + 1, p0 and p3 their outer neighbours (reflected at
  // the ends, P[-1] = 2 P[0] - P[1]).
  vec4 q1 = strandPoint(s, 0u);
  strandPoints[strand.firstPoint] = q1;
  // The head's distance the walk found at q1 and q2 (the root is never pushed).
  float head1 = kHeadUnknownDistance, head2 = kHeadUnknownDistance;
  vec4 q2 = s.count > 1u ? keptPoint(s, 1u, q1.xyz, strand.firstPoint, head2) : q1;
  vec3 p0 = 2.0 * q1.xyz - q2.xyz;
  // The knot intervals d01 = |p1 - p0|^0.5 and d12 = |p2 - p1|^0.5, carried along with the window.
  float d12 = knotInterval(q1.xyz, q2.xyz);
  float d01 = d12; // the reflected neighbour
  for (uint k = 0u; k + 1u < s.count; ++k) {
    strandPoints[strand.firstPoint + k + 1u] = q2;
    float head3 = kHeadUnknownDistance;
    vec4 q3 = k + 2u < s.count ? keptPoint(s, k + 2u, q2.xyz, strand.firstPoint, head3) : vec4(2.0 * q2.xyz - q1.xyz, 0.0);
    float d23 = knotInterval(q2.xyz, q3.xyz);
    CubicSegment segment = catmullRomSegment(p0, q1.xyz, q2.xyz, q3.xyz, d01, d12, d23);

    // The segment's first render point is control point k; the root (k = 0) never moves.
    emitSegment(out0 + k * samples, segment, q1, q2, head1, head2, samples, k > 0u, collide);
    p0 = q1.xyz;
    q1 = q2;
    q2 = q3;
    d01 = d12;
    d12 = d23;
    head1 = head2;
    head2 = head3;
  }
  // The strand ends on its last control point (q1 after the loop): a segment of that one point.
  CubicSegment end = CubicSegment(q1.xyz, vec3(0.0), vec3(0.0), vec3(0.0));
  emitSegment(out0 + (s.count - 1u) * samples, end, q1, q1, head1, head1, 1u, s.count > 1u, collide);
}
