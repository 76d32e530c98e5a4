// Buffer declarations of the wisp-formation kernels, from the binding indices in hair_shared.h.
// A kernel defines the HS_USE_* switches for the buffers it touches before including this file.
#ifndef HAIRSKETCH_FORMATION_BINDINGS_GLSL
#define HAIRSKETCH_FORMATION_BINDINGS_GLSL

#extension GL_EXT_control_flow_attributes : require
#include "hair_shared.h"

layout(local_size_x = kWorkgroupSize, local_size_x_id = 0) in; // size: ComputePass::setWorkgroupSize
layout(push_constant) uniform Push { FormationPush push; };

#ifdef HS_USE_PATCH
layout(std140, set = 0, binding = kBindingPatch) uniform ScalpBlock { ScalpPatchGpu scalp; } uScalp;
#endif
layout(std430, set = 0, binding = kBindingWisps) readonly buffer WispBuffer { WispGpu wisps[]; };
layout(std430, set = 0, binding = kBindingControlPoints) readonly buffer ControlPointBuffer { ControlPointGpu controlPoints[]; };
layout(std430, set = 0, binding = kBindingStrands) readonly buffer StrandBuffer { StrandGpu strands[]; };
#ifdef HS_WRITE_ROOTS
layout(std430, set = 0, binding = kBindingStrandRoots) writeonly buffer RootBuffer { StrandRootGpu roots[]; };
#else
layout(std430, set = 0, binding = kBindingStrandRoots) readonly buffer RootBuffer { StrandRootGpu roots[]; };
#endif
#ifdef HS_USE_FRAMES
#ifdef HS_WRITE_FRAMES
layout(std430, set = 0, binding = kBindingFrames) writeonly buffer FrameBuffer { FrameGpu frames[]; };
#else
layout(std430, set = 0, binding = kBindingFrames) readonly buffer FrameBuffer { FrameGpu frames[]; };
#endif
#endif
#ifdef HS_USE_STRAND_POINTS
layout(std430, set = 0, binding = kBindingStrandPoints) buffer StrandPointBuffer { vec4 strandPoints[]; };
#endif
#ifdef HS_USE_EXPLICIT_OFFSETS
layout(std430, set = 0, binding = kBindingExplicitOffsets) readonly buffer ExplicitOffsetBuffer { vec4 explicitOffsets[]; };
#endif
#ifdef HS_USE_RENDER_POINTS
layout(std430, set = 0, binding = kBindingRenderPoints) writeonly buffer RenderPointBuffer { vec4 renderPoints[]; };
#endif

#endif
