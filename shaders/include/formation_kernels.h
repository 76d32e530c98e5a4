// The buffers each wisp-formation kernel binds, declared once for both compilers: the GLSL declares
// them from these lists (formation_bindings.glsl) and the host binds them from the same lists
// (compute/gpu/FormationPass.cpp). Each side defines, before expanding a list:
//   HS_PATCH()                           the scalp patch uniform (kBindingPatch)
//   HS_BUFFER(slot, access, Type, name)  a storage buffer `Type name[]` at binding `slot`; access is
//                                        HS_READ, HS_WRITE or HS_READ_WRITE; `name` is also the
//                                        HairBuffers member the host binds there.
#ifndef HAIRSKETCH_FORMATION_KERNELS_H
#define HAIRSKETCH_FORMATION_KERNELS_H

#define HS_SPIRAL_ROOTS_BUFFERS                                                                    \
  HS_PATCH()                                                                                       \
  HS_BUFFER(kBindingWisps, HS_READ, WispGpu, wisps)                                                \
  HS_BUFFER(kBindingControlPoints, HS_READ, ControlPointGpu, controlPoints)                       \
  HS_BUFFER(kBindingStrands, HS_READ, StrandGpu, strands)                                          \
  HS_BUFFER(kBindingStrandRoots, HS_WRITE, StrandRootGpu, roots)                                   \
  HS_BUFFER(kBindingExplicitOffsets, HS_READ, vec4, explicitOffsets)

#define HS_SKELETON_FRAMES_BUFFERS                                                                 \
  HS_BUFFER(kBindingWisps, HS_READ, WispGpu, wisps)                                                \
  HS_BUFFER(kBindingControlPoints, HS_READ, ControlPointGpu, controlPoints)                       \
  HS_BUFFER(kBindingStrands, HS_READ, StrandGpu, strands)                                          \
  HS_BUFFER(kBindingStrandRoots, HS_READ, StrandRootGpu, roots)                                    \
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
  HS_BUFFER(kBindingStrandPoints, HS_READ_WRITE, vec4, strandPoints)

#define HS_SPLINE_EXPAND_BUFFERS                                                                   \
  HS_BUFFER(kBindingWisps, HS_READ, WispGpu, wisps)                                                \
  HS_BUFFER(kBindingControlPoints, HS_READ, ControlPointGpu, controlPoints)                       \
  HS_BUFFER(kBindingStrands, HS_READ, StrandGpu, strands)                                          \
  HS_BUFFER(kBindingStrandRoots, HS_READ, StrandRootGpu, roots)                                    \
  HS_BUFFER(kBindingStrandPoints, HS_READ_WRITE, vec4, strandPoints)                              \
  HS_BUFFER(kBindingRenderPoints, HS_WRITE, vec4, renderPoints)

#endif
