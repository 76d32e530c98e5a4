#version 460
#extension GL_GOOGLE_include_directive : require
// Strands as one-pixel lines: an indexed line strip per batch (a primitive restart between
// strands), the render points read as vertex attributes. Each segment is shaded once, here, with
// its own direction: the first vertex of a segment provokes its flat colour, and that vertex's
// `next` is the segment's other end, so the fragment shader only writes the colour: on lavapipe
// that let the window's frame budget draw about twice the strands at its low levels, where the
// density compensation's wide lines fill many pixels a segment (docs/performance.md). A strand
// narrower than the line keeps its true coverage as alpha.
#include "render_bindings.glsl"
#include "hash.glsl"
#include "hair_shading.glsl"

layout(location = 0) in vec4 inPoint;  // xyz, w = width (scene units)
layout(location = 1) in vec4 inNext;   // the render point after it in the buffer
layout(location = 2) in float inAlong; // root 0 .. tip 1
layout(location = 3) in uint inStrand; // the strand's index in the whole hairstyle

layout(location = 0) flat out vec4 vColor; // hairColor, alpha
layout(push_constant) uniform Push { HairDrawPush push; };

void main() {
  vec4 clip = camera.viewProjection * vec4(inPoint.xyz, 1.0);
  gl_Position = clip;
  vec3 d = inNext.xyz - inPoint.xyz;
  vec3 tangent = dot(d, d) > 0.0 ? normalize(d) : vec3(0.0, 1.0, 0.0);
  float widthPixels = inPoint.w * push.widthScale * camera.focalPixels / max(clip.w, 1e-6);
  float coverage = min(widthPixels / push.minPixels, 1.0);
  vColor = vec4(hairColor(tangent, inPoint.xyz, inAlong, inStrand), shading.opacity * coverage);
}
