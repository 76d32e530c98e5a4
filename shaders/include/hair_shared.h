// Data layouts shared by the C++ host and the GLSL kernels: one definition, read by both compilers.
// Only float/int/uint/vec2/vec4/mat4 members (std430-safe), explicit padding, and a size check for
// every struct on the C++ side. Binding indices and workgroup sizes live here too, so a pass and its
// shader can never disagree.
#ifndef HAIRSKETCH_HAIR_SHARED_H
#define HAIRSKETCH_HAIR_SHARED_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
namespace hs::gpu {
using vec2 = glm::vec2;
using vec4 = glm::vec4;
using mat4 = glm::mat4;
using uint = std::uint32_t;
#define HS_CONST constexpr
#define HS_SIZE_CHECK(type, bytes) static_assert(sizeof(type) == (bytes), #type " layout changed")
#else
#define HS_CONST const
#define HS_SIZE_CHECK(type, bytes)
#endif

// ---------------------------------------------------------------------------------------------
// Sizes
HS_CONST uint kWorkgroupSize = 64u;        // 1D compute kernels: one strand (or cell) per invocation
// The per-wisp kernels (dynamics, key frames, skeleton frames): a hairstyle has tens to
// hundreds of wisps, and a workgroup runs on one of lavapipe's threads, so small groups spread them
// over every core (measured in docs/performance.md); a GPU packs several such groups per unit.
HS_CONST uint kWispWorkgroupSize = 8u;
HS_CONST uint kPatchGridSize = 6u;         // the 6x6 Catmull-Rom scalp patch of the paper (§4.2.1)
HS_CONST uint kMaxControlPoints = 64u;     // control points of one strand, after loop-to-helix
HS_CONST uint kMaxSamplesPerSegment = 16u; // render points per control-point segment

// ---------------------------------------------------------------------------------------------
// Scalp patch: 6x6 control points, row-major in v (index = v * 6 + u), xyz used.
struct ScalpPatchGpu {
  vec4 controlPoints[36];
};
HS_SIZE_CHECK(ScalpPatchGpu, 576);

// One wisp: a skeleton strand the user drew and its imitators. Its control points are
// controlPoints[firstControlPoint .. +controlPointCount); its strands are
// strands[firstStrand .. +strandCount), the first of which (imitator index 0) is the skeleton.
struct WispGpu {
  uint firstControlPoint;
  uint controlPointCount;
  uint firstStrand;
  uint strandCount;
  vec2 rootUV;          // skeleton root in patch (u,v)
  uint seed;            // fuzziness random stream
  uint samplesPerSegment;
  float spiralStep;     // Archimedes spiral angle increment, radians (the paper's 30 degrees)
  float fuzzinessRadius; // sphere radius, scene units, for fuzziness 1
  float thicknessRoot;  // strand width at the root, scene units
  float thicknessTip;   // strand width at the tip
  // Strands growing out of or shrinking into their roots between two key frames of different
  // strand counts (keyframe_interpolate.comp writes both): 0, or the first imitator index drawn at
  // partialScale of its length (0: collapsed on its root, 1: whole). 0 outside key frames.
  uint partialFrom;
  float partialScale;
  // Key-frame playback (keyed = 1, written by keyframe_interpolate.comp every frame): the strands'
  // random streams pass from key A's (seed, jitterA) to key B's (seedB, jitterB) by styleBlend:
  // fuzziness offsets and width scales of both are blended, so each key draws exactly its own.
  // Otherwise (keyed = 0) a strand's width scale is StrandGpu.thicknessScale and its stream `seed`.
  uint keyed;
  uint seedB;
  float jitterA;
  float jitterB;
  float styleBlend;
  uint pad0;
};
HS_SIZE_CHECK(WispGpu, 80);

// A captured skeleton control point with its per-point style (§3.3).
struct ControlPointGpu {
  vec4 position;   // xyz; w = 1
  float closeness; // Archimedes spiral coefficient c_ij, patch-uv units per radian
  float fuzziness; // 0 = none, 1 = the wisp's full perturbation sphere
  float pad0;
  float pad1;
};
HS_SIZE_CHECK(ControlPointGpu, 32);

// One strand of a wisp. Its control points are strandPoints[firstPoint .. +pointCount) and its
// expanded render points renderPoints[firstRenderPoint .. +renderPointCount).
struct StrandGpu {
  uint wisp;
  uint imitatorIndex; // k in theta_k = k * spiralStep; 0 = skeleton
  uint firstPoint;
  uint pointCount;
  uint firstRenderPoint;
  uint renderPointCount;
  float thicknessScale; // per-strand variation of the wisp's thickness
  uint flags;           // kStrandExplicit
};
HS_SIZE_CHECK(StrandGpu, 32);

// An explicit (imported) strand: its root and its points' offsets from the skeleton are given, in
// explicitOffsets[firstPoint .. +pointCount), instead of coming from the spiral and the closeness.
// explicitOffsets[firstPoint] is the root (xyz, scene units); point j > 0 is
// controlPoints[first + s] + o.x * normal_s + o.y * binormal_s + o.z * tangent_s with s = uint(o.w),
// the skeleton control point it follows, in that point's rotation-minimising frame.
HS_CONST uint kStrandExplicit = 1u;

// Written by the spiral-roots pass: where a strand leaves the scalp.
struct StrandRootGpu {
  vec4 position; // xyz on the patch
  vec4 normal;   // unit patch normal, outward
  vec2 uv;       // patch coordinates of the root
  vec2 pad0;
};
HS_SIZE_CHECK(StrandRootGpu, 48);

// Rotation-minimising frame of a skeleton control point: the offsets of imitators are carried
// along the strand in this frame.
struct FrameGpu {
  vec4 tangent;
  vec4 normal;
  vec4 binormal;
};
HS_SIZE_CHECK(FrameGpu, 48);

// Render point: xyz, w = strand width at that point (scene units).
// Strand control points use the same vec4 layout (w = width).

// ---------------------------------------------------------------------------------------------
// Push constants of the formation kernels.
struct FormationPush {
  uint count;      // wisps or strands, whichever the kernel iterates over
  float margin;    // strand formation: render points end at least this far outside the head
  uint collide;    // strand formation and fuzziness: kCollideNone, kCollideEverything or kCollideControlPoints
  uint levelOrder; // strand formation: 1 when invocation i forms strand strandLevelOrder[i] (a level of detail)
  uint lengths;    // strand formation and fuzziness: kLengthsFree, kLengthsRecord or kLengthsKeep
};
HS_SIZE_CHECK(FormationPush, 20);

// What the strand formation does with the head (FormationPush.collide):
HS_CONST uint kCollideNone = 0u;          // nothing
HS_CONST uint kCollideEverything = 1u;    // control points pushed out by the walk, then every render point
HS_CONST uint kCollideControlPoints = 2u; // the control points only (a bench variant: --collision control)

// What the strand formation (and, for explicit strands, the fuzziness pass) does with the lengths
// of a strand's control-point segments, strandRestLengths[firstPoint + j] for segment j-1 -> j:
HS_CONST uint kLengthsFree = 0u;   // nothing: the strand is what the skeleton and the offsets make it
HS_CONST uint kLengthsRecord = 1u; // writes each segment's length (the hairstyle formed at rest)
HS_CONST uint kLengthsKeep = 2u;   // follow the leader: from the root out, each point moves along the
                                   // line from the point before it to its recorded distance
// With kLengthsKeep and the head: a point put back at its length that falls into the head is turned
// about the point before it, at most this many Newton steps, the slope taken as at least
// kKeptMinSlope (strand_lengths.glsl).
HS_CONST uint kKeptRounds = 8u;
HS_CONST float kKeptMinSlope = 0.1f;

// Bindings of the formation kernels (set 0). Each kernel uses the subset it needs.
HS_CONST uint kBindingPatch = 0u;        // uniform ScalpPatchGpu
HS_CONST uint kBindingWisps = 1u;        // WispGpu[]
HS_CONST uint kBindingControlPoints = 2u;// ControlPointGpu[]
HS_CONST uint kBindingStrands = 3u;      // StrandGpu[]
HS_CONST uint kBindingStrandRoots = 4u;  // StrandRootGpu[]
HS_CONST uint kBindingFrames = 5u;       // FrameGpu[] (one per skeleton control point)
HS_CONST uint kBindingStrandPoints = 6u; // vec4[] (one per strand control point)
HS_CONST uint kBindingRenderPoints = 7u; // vec4[] (one per render point)
HS_CONST uint kBindingExplicitOffsets = 8u; // vec4[] (one per strand control point; one element when no strand is explicit)
HS_CONST uint kBindingFormationSdfGrid = 9u;   // uniform GridGpu (strand formation, fuzziness: the head distance grid)
HS_CONST uint kBindingFormationSdfCells = 10u; // vec4 texels, 2 per cell (strand formation, fuzziness)
HS_CONST uint kBindingStrandLevelOrder = 11u;  // uint[] the strands in level-of-detail order (strand formation)
HS_CONST uint kBindingStrandRestLengths = 12u; // float[] per strand control point: its segment's rest length
HS_CONST uint kBindingStrandRootTexels = 13u;  // the roots again, read as vec4 texels (strand formation)

// ---------------------------------------------------------------------------------------------
// Rendering
struct CameraGpu {
  mat4 viewProjection;
  vec4 eye;          // xyz
  vec4 lightDir;     // xyz, unit, toward the light
  vec2 viewport;      // pixels
  float focalPixels;  // pixels covered by one scene unit at unit view depth (projection[1][1] * height / 2)
  float pad0;
};
HS_SIZE_CHECK(CameraGpu, 112);

struct HairShadingGpu {
  vec4 rootColor;
  vec4 tipColor;
  vec4 skinColor;
  float specularPower;    // Kajiya-Kay primary highlight exponent
  float specularStrength;
  float secondaryShift;   // shift of the coloured secondary highlight along the tangent
  float opacity;          // strand alpha at full pixel coverage
};
HS_SIZE_CHECK(HairShadingGpu, 64);

HS_CONST uint kBindingRenderCamera = 0u;   // uniform CameraGpu
HS_CONST uint kBindingRenderPointsIn = 1u; // vec4[] render points (hair pipeline)
HS_CONST uint kBindingRenderStrands = 2u;  // StrandGpu[] (hair pipeline)
HS_CONST uint kBindingRenderShading = 3u;  // uniform HairShadingGpu
HS_CONST uint kBindingHeadPositions = 4u;  // vec4[] head mesh positions (head pipeline)
HS_CONST uint kBindingHeadNormals = 5u;    // vec4[] head mesh normals (head pipeline)
HS_CONST uint kBindingRenderLineAttributes = 6u; // LineAttributesGpu[] per render point (compute strands)
HS_CONST uint kBindingRasterHeadDepth = 7u;      // float[] per pixel: the head's depth (compute strands)
HS_CONST uint kBindingRasterPixels = 8u;         // uint[kRasterPixelWords] per pixel (compute strands)
HS_CONST uint kBindingRenderStrandOrder = 9u;    // uint[] strands in level-of-detail order per wisp (ribbons)
HS_CONST uint kBindingLineLevelSlots = 10u;      // uint[] per strand in level order: the strand, where its strip starts among the strips in level order (lines)
HS_CONST uint kBindingLineIndices = 11u;         // uint[] the line strips: in layout order, then in level order (lines)
HS_CONST uint kBindingLineEnds = 12u;            // uint[] per strip, layout order then level order: where its restart indices start (lines)

// Per render point, for drawing it: its place along its strand (root 0 .. tip 1), the strand's
// index in the whole hairstyle and its level-of-detail key (StrandLevels: drawn when the level is
// above it). A point with along = 1 ends its strand and starts no segment.
struct LineAttributesGpu {
  float along;
  uint strand;
  float levelKey;
  uint pad0;
};
HS_SIZE_CHECK(LineAttributesGpu, 16);

// The compute strand rasterizer's words per pixel: the nearest hair's view depth (bits inverted,
// so that atomicMax keeps the nearest and 0 is "none"), then fixed-point sums of colour x alpha x
// weight (r, g, b), of alpha x weight, and of -log(1 - alpha) (the transmittance, whatever the
// order). The weight falls off with depth behind the nearest hair.
HS_CONST uint kRasterPixelWords = 6u;
HS_CONST float kRasterFixedPoint = 4096.0;

struct StrandRasterPush {
  uint pointCount;    // render points of the batch
  float level;        // strands with a level key at or above it are not drawn
  float widthScale;   // as HairDrawPush
  float depthFalloff; // scene units behind the nearest hair at which the weight falls to 1/e
  uint firstPoint;    // of this dispatch (a batch takes several past the workgroup count limit)
  float minPixels;    // as HairDrawPush: the pixels across a segment's coverage is spread over
  uint pad1;
  uint pad2;
};
HS_SIZE_CHECK(StrandRasterPush, 32);

// Push constants of line_indices.comp: the strands whose strips it writes (the whole batch in the
// layout's order, or the first of its level order), where the strips in level order start in the
// index buffer, and the pixels a render point left out may lie from the strip drawn.
// occluder*: the head's convex stand-in as the strips leave out what it hides (app/render/
// LineDetail.h's LineOccluder): a point p is in the unit ball's space at p * scale + offset, the
// eye at occluderEye; occluderScale.w is 1 when it hides anything, 0 when not.
struct LineIndicesPush {
  uint strandCount;
  uint levelStart;
  float tolerancePixels;
  uint levelOrder; // 1: the strips in level order, 0: in the layout's order
  vec4 occluderScale;
  vec4 occluderOffset;
  vec4 occluderEye;
  uint endsStart; // where these strips' ends start in the ends buffer
  uint pad0, pad1, pad2;
};
HS_SIZE_CHECK(LineIndicesPush, 80);

// Push constants of a draw of hair: the index its strand 0 has in the whole hairstyle (a batch's
// first strand), so the per-strand colour variation is the same whichever batch draws the strand;
// and a factor on every strand's width in pixels (1 at full density; above 1 when fewer strands
// stand for the whole hairstyle: the density compensation).
// Ribbons also take `levelOrder`: 1 when fewer than all strands are drawn, each wisp's instances
// looking their strands up in level-of-detail order; 0 at full density, instance = strand, in the
// layout's order (the full picture is every quality figure's reference). `minPixels` is the
// narrowest a strand is drawn, in pixels (a line's width), over which a thinner strand's coverage
// is spread as alpha: 1 at full density, more when each strand stands for several.
struct HairDrawPush {
  uint firstStrand;
  float widthScale;
  uint levelOrder;
  float minPixels;
};
HS_SIZE_CHECK(HairDrawPush, 16);

// ---------------------------------------------------------------------------------------------
// Physics (§4.1)

// A 3D grid of cells over the head, shared by the head's signed distance field (values at cell
// corners) and the GSFS force field (one force per cell).
struct GridGpu {
  vec4 origin;       // xyz: world position of corner (0,0,0)
  vec4 cellSize;     // xyz: size of one cell; w: the head distance grid's slope bound (HeadDistanceField::slopeBound()), 0 in the force grid
  uint cellsX;
  uint cellsY;
  uint cellsZ;
  uint pad0;
};
HS_SIZE_CHECK(GridGpu, 48);

// One segment of a lifted force stroke between two consecutive intersections with grid walls
// (Fig. 7): the cells the segment crosses receive its direction times strength.
struct ForceSegmentGpu {
  vec4 start;        // xyz
  vec4 end;          // xyz
  float strength;    // acceleration, scene units / s^2, at the start of the stroke's life
  float startTime;   // seconds on the timeline
  float duration;    // seconds the gust lasts (fading linearly); <= 0: a steady wind
  float pad0;
};
HS_SIZE_CHECK(ForceSegmentGpu, 48);

// A run of consecutive segments that share their timing (one stroke): the field is linear in the
// segments' time factors, so each group's field is splatted once, at full strength, on the host
// (sparseForceField, ForceFieldBuffers.h), and every frame only weighs the groups' fields by their
// time factors (force_field.comp).
struct ForceGroupGpu {
  uint firstSegment;
  uint segmentCount;
  float startTime;   // as its segments'
  float duration;
};
HS_SIZE_CHECK(ForceGroupGpu, 16);

// One group's field at one cell, at full strength. A cell's entries are consecutive, their groups
// ascending; only the cells a group's segments reach have one.
struct ForceEntryGpu {
  float forceX; // acceleration, scene units / s^2
  float forceY;
  float forceZ;
  uint group;   // index into the groups
};
HS_SIZE_CHECK(ForceEntryGpu, 16);

struct ForceFieldPush {
  float time;        // timeline seconds the field is evaluated at (force_field.comp)
  uint cellCount;
};
HS_SIZE_CHECK(ForceFieldPush, 8);

// Bindings of force_field.comp.
HS_CONST uint kBindingFieldForces = 0u;     // vec4[] one acceleration per cell (xyz)
HS_CONST uint kBindingFieldGroups = 1u;     // ForceGroupGpu[]
HS_CONST uint kBindingFieldCellStarts = 2u; // uint[cells + 1]: cell c's entries are [starts[c], starts[c + 1])
HS_CONST uint kBindingFieldEntries = 3u;    // ForceEntryGpu[]

// Head collision against the signed distance field sampled on a GridGpu (values at cell corners,
// index = (z * (cellsY + 1) + y) * (cellsX + 1) + x). A shader that includes head_sdf.glsl declares
// `sdfGrid` (GridGpu) and `sdfCells` (the cells' corners: vec4 texels, HeadDistanceBuffers::cells)
// at these bindings of its own set.
struct CollisionPush {
  uint count;        // strands
  float margin;      // points end at least this far outside the head (scene units)
  uint spanBound;    // 1: points the slope bound clears take no sample; 0: every point is sampled
  uint pad0;
};
HS_SIZE_CHECK(CollisionPush, 16);

HS_CONST uint kBindingCollisionStrands = 0u;      // StrandGpu[]
HS_CONST uint kBindingCollisionPoints = 1u;       // vec4[] render points, pushed out in place
HS_CONST uint kBindingCollisionSdfGrid = 2u;      // uniform GridGpu
HS_CONST uint kBindingCollisionSdfCells = 3u;    // vec4 texels, 2 per cell

// Dynamics of the physical masses (§4.1.1). One mass per skeleton control point, indexed like
// controlPoints (WispGpu.firstControlPoint). Each mass carries a frame along the mass chain
// (parallel transport from the wisp's fixed root frame); detail vectors live in those frames.
struct MassGpu {
  vec4 position; // xyz now
  vec4 previous; // xyz one step ago (Verlet)
};
HS_SIZE_CHECK(MassGpu, 32);

struct MassRestGpu {
  vec4 target;        // xyz: where the shape pull takes the mass; w: rest length to the previous mass
  vec4 restDirection; // xyz: unit direction from the previous mass, in the wisp's root frame
  vec4 detail;        // xyz: detail vector (control point - mass) in this mass's frame at rest
};
HS_SIZE_CHECK(MassRestGpu, 48);

struct DynamicsParamsGpu {
  vec4 gravity;          // xyz, scene units / s^2
  float stepSeconds;     // one sub-step
  float damping;         // fraction of velocity lost per sub-step
  float rootStiffness;   // pull of the first segment toward its rest direction, per sub-step
  float bendStiffness;   // pull of later segments toward their rest directions, per sub-step
  float shapeStiffness;  // pull of every mass toward its target, per sub-step
  float collisionMargin;
  float friction;        // fraction of tangential motion removed on contact
  uint subSteps;
  uint wispCount;
  uint useForceField;    // 0 or 1
  uint useCollision;     // 0 or 1
  uint pad0;
};
HS_SIZE_CHECK(DynamicsParamsGpu, 64);

HS_CONST uint kBindingDynamicsWisps = 0u;       // WispGpu[]
HS_CONST uint kBindingDynamicsMasses = 1u;      // MassGpu[]
HS_CONST uint kBindingDynamicsRest = 2u;        // MassRestGpu[], read as vec4 texels (3 per record)
HS_CONST uint kBindingDynamicsRootFrames = 3u;  // FrameGpu[] per wisp, fixed to the head
HS_CONST uint kBindingDynamicsParams = 4u;      // uniform DynamicsParamsGpu
HS_CONST uint kBindingDynamicsSdfGrid = 5u;     // uniform GridGpu (head distance)
HS_CONST uint kBindingDynamicsSdfCells = 6u;   // vec4 texels, 2 per cell
HS_CONST uint kBindingDynamicsFieldGrid = 7u;   // uniform GridGpu (force field)
HS_CONST uint kBindingDynamicsFieldForces = 8u; // vec4[], read as texels

// Push constants of the dynamics kernel: length-constraint sweeps per sub-step.
struct DynamicsPush {
  uint sweeps;
  uint field;  // 1: the GSFS field acts this frame (ForceFieldPass::acts); 0: it is zero and not read
  uint pad1;
  uint pad2;
};
HS_SIZE_CHECK(DynamicsPush, 16);
HS_CONST uint kBindingDynamicsControlPoints = 9u; // ControlPointGpu[], written by the dynamics' reconstruction
HS_CONST uint kBindingDynamicsMassTexels = 10u;   // the masses again, read as vec4 texels (2 per MassGpu)
HS_CONST uint kBindingDynamicsPatch = 11u;        // uniform ScalpPatchGpu (the normal under each root)
HS_CONST uint kBindingDynamicsFrames = 12u;       // FrameGpu[] per control point: the skeleton frames, written

#ifdef __cplusplus
} // namespace hs::gpu
#endif
#endif
