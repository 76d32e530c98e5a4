#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require
// Key-frame in-betweens: the skeletons and roots on the path between the frame's two keys
// (keyframe_interpolate.glsl).
#define HS_KERNEL_BUFFERS HS_KEYFRAME_INTERPOLATE_BUFFERS
#include "keyframe_interpolate.glsl"
