#version 460
#extension GL_GOOGLE_include_directive : require
// Strands as one-pixel lines: an indexed line strip per batch (a primitive restart between
// strands), the render points read as vertex attributes. Each segment is shaded with its own
// direction (the first vertex of a segment provokes its flat values, and that vertex's `next` is
// the segment's other end). A strand narrower than the line keeps its true coverage as alpha.
#include "render_bindings.glsl"

layout(location = 0) in vec4 inPoint;  // xyz, w = width (scene units)
layout(location = 1) in vec4 inNext;   // the render point after it in the buffer
layout(location = 2) in float inAlong; // root 0 .. tip 1
layout(location = 3) in uint inStrand; // the strand's index in the whole hairstyle

layout(location = 0) flat out vec3 vTangent;
layout(location = 1) out vec3 vWorld;
layout(location = 2) out float vAlong;
layout(location = 3) out float vCoverage;
layout(location = 4) flat out uint vStrand;
layout(push_constant) uniform Push { HairDrawPush push; };

void main() {
  vec4 clip = camera.viewProjection * vec4(inPoint.xyz, 1.0);
  gl_Position = clip;
  vec3 d = inNext.xyz - inPoint.xyz;
  vTangent = dot(d, d) > 0.0 ? normalize(d) : vec3(0.0, 1.0, 0.0);
  vWorld = inPoint.xyz;
  vAlong = inAlong;
  float widthPixels = inPoint.w * push.widthScale * camera.focalPixels / max(clip.w, 1e-6);
  vCoverage = min(widthPixels / push.minPixels, 1.0);
  vStrand = inStrand;
}
