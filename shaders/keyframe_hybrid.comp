#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require
// The physics–key-frame hybrid's in-betweens: the path between the frame's two keys, written as
// the skeletons and as the rest state the dynamics then pull toward (keyframe_interpolate.glsl).
#define HS_KEYFRAME_HYBRID
#define HS_KERNEL_BUFFERS HS_KEYFRAME_HYBRID_BUFFERS
#include "keyframe_interpolate.glsl"
