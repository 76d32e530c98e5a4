// The buffers every compute kernel binds, declared once for both compilers: each kernel's GLSL
// declares them from its list (kernel_buffers.glsl) and its pass on the host binds them from the
// same list (compute/gpu/*Pass.cpp), so a binding's index, kind and place in the set cannot
// differ between the two. Each side defines, before expanding a list:
//   HS_UNIFORM(slot, Type, name)         a uniform block holding `Type name` at binding `slot`
//   HS_BUFFER(slot, access, Type, name)  a storage buffer `Type name[]` at binding `slot`; access is
//                                        HS_READ, HS_WRITE or HS_READ_WRITE
//   HS_VEC4S(slot, name)                 a buffer of vec4s (or of structs of them) read a vec4 at
//                                        a time with texelFetch (a uniform texel buffer,
//                                        `samplerBuffer name`): lavapipe fetches texels for 8
//                                        invocations at once (its texture path), where a storage
//                                        buffer read at a per-invocation index is a loop over them
// `name` is the name the GLSL uses, and the name the host gives the buffer it binds there.
#ifndef HAIRSKETCH_KERNEL_BINDINGS_H
#define HAIRSKETCH_KERNEL_BINDINGS_H

// ---- Wisp formation (formation_bindings.glsl; the host's names are HairBuffers members)

#define HS_SPIRAL_ROOTS_BUFFERS                                                                    \
  HS_UNIFORM(kBindingPatch, ScalpPatchGpu, scalp)                                                  \
  HS_BUFFER(kBindingWisps, HS_READ, WispGpu, wisps)                                                \
  HS_BUFFER(kBindingControlPoints, HS_READ, ControlPointGpu, controlPoints)                       \
  HS_BUFFER(kBindingStrands, HS_READ, StrandGpu, strands)                                          \
  HS_BUFFER(kBindingStrandRoots, HS_WRITE, StrandRootGpu, roots)                                   \
  HS_BUFFER(kBindingExplicitOffsets, HS_READ, vec4, explicitOffsets)

#define HS_SKELETON_FRAMES_BUFFERS                                                                 \
  HS_UNIFORM(kBindingPatch, ScalpPatchGpu, scalp)                                                  \
  HS_BUFFER(kBindingWisps, HS_READ, WispGpu, wisps)                                                \
  HS_VEC4S(kBindingControlPoints, controlPoints)                                                   \
  HS_BUFFER(kBindingFrames, HS_WRITE, FrameGpu, frames)

#define HS_IMITATOR_OFFSETS_BUFFERS                                                                \
  HS_BUFFER(kBindingWisps, HS_READ, WispGpu, wisps)                                                \
  HS_BUFFER(kBindingControlPoints, HS_READ, ControlPointGpu, controlPoints)                       \
  HS_BUFFER(kBindingStrands, HS_READ, StrandGpu, strands)                                          \
  HS_BUFFER(kBindingStrandRoots, HS_READ, StrandRootGpu, roots)                                    \
  HS_BUFFER(kBindingExplicitOffsets, HS_READ, vec4, explicitOffsets)                               \
  HS_BUFFER(kBindingFrames, HS_READ, FrameGpu, frames)                                             \
  HS_BUFFER(kBindingStrandPoints, HS_READ_WRITE, vec4, strandPoints)

#define HS_FUZZINESS_BUFFERS                                                                       \
  HS_BUFFER(kBindingWisps, HS_READ, WispGpu, wisps)                                                \
  HS_BUFFER(kBindingControlPoints, HS_READ, ControlPointGpu, controlPoints)                       \
  HS_BUFFER(kBindingStrands, HS_READ, StrandGpu, strands)                                          \
  HS_BUFFER(kBindingStrandRoots, HS_READ, StrandRootGpu, roots)                                    \
  HS_BUFFER(kBindingStrandPoints, HS_READ_WRITE, vec4, strandPoints)                              \
  HS_BUFFER(kBindingStrandRestLengths, HS_READ_WRITE, float, strandRestLengths)                    \
  HS_UNIFORM(kBindingFormationSdfGrid, GridGpu, sdfGrid)                                           \
  HS_VEC4S(kBindingFormationSdfCells, sdfCells)

#define HS_SPLINE_EXPAND_BUFFERS                                                                   \
  HS_BUFFER(kBindingWisps, HS_READ, WispGpu, wisps)                                                \
  HS_BUFFER(kBindingControlPoints, HS_READ, ControlPointGpu, controlPoints)                       \
  HS_BUFFER(kBindingStrands, HS_READ, StrandGpu, strands)                                          \
  HS_BUFFER(kBindingStrandRoots, HS_READ, StrandRootGpu, roots)                                    \
  HS_BUFFER(kBindingStrandPoints, HS_READ_WRITE, vec4, strandPoints)                              \
  HS_BUFFER(kBindingRenderPoints, HS_WRITE, vec4, renderPoints)

// The fused strand formation (spiral roots, imitator offsets, fuzziness, spline expansion and head
// collision).
#define HS_STRAND_FORMATION_BUFFERS                                                                \
  HS_UNIFORM(kBindingPatch, ScalpPatchGpu, scalp)                                                  \
  HS_BUFFER(kBindingWisps, HS_READ, WispGpu, wisps)                                                \
  HS_VEC4S(kBindingControlPoints, controlPoints)                                                   \
  HS_BUFFER(kBindingStrands, HS_READ, StrandGpu, strands)                                          \
  HS_BUFFER(kBindingStrandRoots, HS_WRITE, StrandRootGpu, roots)                                   \
  HS_VEC4S(kBindingStrandRootTexels, rootTexels)                                                   \
  HS_VEC4S(kBindingFrames, frames)                                                                 \
  HS_BUFFER(kBindingStrandPoints, HS_WRITE, vec4, strandPoints)                                    \
  HS_BUFFER(kBindingRenderPoints, HS_WRITE, vec4, renderPoints)                                    \
  HS_BUFFER(kBindingStrandLevelOrder, HS_READ, uint, strandLevelOrder)                             \
  HS_UNIFORM(kBindingFormationSdfGrid, GridGpu, sdfGrid)                                           \
  HS_VEC4S(kBindingFormationSdfCells, sdfCells)                                                    \
  HS_BUFFER(kBindingStrandRestLengths, HS_READ_WRITE, float, strandRestLengths)                    \
  HS_VEC4S(kBindingExplicitOffsets, explicitOffsets)

// ---- Head collision of the render points
#define HS_HEAD_COLLISION_BUFFERS                                                                  \
  HS_BUFFER(kBindingCollisionStrands, HS_READ, StrandGpu, strands)                                 \
  HS_BUFFER(kBindingCollisionPoints, HS_READ_WRITE, vec4, points)                                  \
  HS_UNIFORM(kBindingCollisionSdfGrid, GridGpu, sdfGrid)                                           \
  HS_VEC4S(kBindingCollisionSdfCells, sdfCells)         

// ---- Physics
#define HS_FORCE_FIELD_BUFFERS                                                                     \
  HS_BUFFER(kBindingFieldGroups, HS_READ, ForceGroupGpu, groups)                                   \
  HS_BUFFER(kBindingFieldCellStarts, HS_READ, uint, cellStarts)                                    \
  HS_BUFFER(kBindingFieldEntries, HS_READ, ForceEntryGpu, entries)                                 \
  HS_BUFFER(kBindingFieldForces, HS_WRITE, vec4, fieldForces)

#define HS_DYNAMICS_BUFFERS                                                                        \
  HS_BUFFER(kBindingDynamicsWisps, HS_READ, WispGpu, wisps)                                        \
  HS_BUFFER(kBindingDynamicsMasses, HS_WRITE, MassGpu, masses)                                     \
  HS_VEC4S(kBindingDynamicsMassTexels, massTexels)                                                 \
  HS_VEC4S(kBindingDynamicsRest, rest)                                                             \
  HS_BUFFER(kBindingDynamicsRootFrames, HS_READ, FrameGpu, rootFrames)                             \
  HS_UNIFORM(kBindingDynamicsParams, DynamicsParamsGpu, params)                                    \
  HS_UNIFORM(kBindingDynamicsSdfGrid, GridGpu, sdfGrid)                                            \
  HS_VEC4S(kBindingDynamicsSdfCells, sdfCells)                                           \
  HS_UNIFORM(kBindingDynamicsFieldGrid, GridGpu, fieldGrid)                                        \
  HS_VEC4S(kBindingDynamicsFieldForces, fieldForces)                                               \
  HS_BUFFER(kBindingDynamicsControlPoints, HS_READ_WRITE, ControlPointGpu, controlPoints)           \
  HS_UNIFORM(kBindingDynamicsPatch, ScalpPatchGpu, scalp)                                          \
  HS_BUFFER(kBindingDynamicsFrames, HS_WRITE, FrameGpu, frames)

// ---- Key frames
#define HS_KEYFRAME_INTERPOLATE_BUFFERS                                                            \
  HS_UNIFORM(kBindingKeyPatch, ScalpPatchGpu, scalp)                                               \
  HS_BUFFER(kBindingKeyTransitions, HS_READ, KeyTransitionGpu, transitions)                        \
  HS_BUFFER(kBindingKeyNodes, HS_READ, ControlPointGpu, keyNodes)                                  \
  HS_BUFFER(kBindingKeyControlPoints, HS_WRITE, ControlPointGpu, controlPoints)                    \
  HS_BUFFER(kBindingKeyWisps, HS_READ_WRITE, WispGpu, wisps)                                       \
  HS_UNIFORM(kBindingKeySdfGrid, GridGpu, sdfGrid)                                                 \
  HS_VEC4S(kBindingKeySdfCells, sdfCells)

// The hybrid's: the interpolation's, and the masses' rest state it writes from the path.
#define HS_KEYFRAME_HYBRID_BUFFERS                                                                 \
  HS_KEYFRAME_INTERPOLATE_BUFFERS                                                                  \
  HS_BUFFER(kBindingKeyMasses, HS_WRITE, MassGpu, masses)                                          \
  HS_BUFFER(kBindingKeyRest, HS_WRITE, MassRestGpu, rest)                                          \
  HS_BUFFER(kBindingKeyRootFrames, HS_READ, FrameGpu, rootFrames)

#endif
