#version 460
#extension GL_GOOGLE_include_directive : require
// The head mesh, pulled from storage buffers by index.
#include "render_bindings.glsl"

layout(std430, set = 0, binding = kBindingHeadPositions) readonly buffer Positions { vec4 positions[]; };
layout(std430, set = 0, binding = kBindingHeadNormals) readonly buffer Normals { vec4 normals[]; };

layout(location = 0) out vec3 vNormal;
layout(location = 1) out vec3 vWorld;

void main() {
  vec3 p = positions[gl_VertexIndex].xyz;
  vNormal = normals[gl_VertexIndex].xyz;
  vWorld = p;
  gl_Position = camera.viewProjection * vec4(p, 1.0);
}
