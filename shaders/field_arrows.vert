#version 460
#extension GL_GOOGLE_include_directive : require
// The GSFS force field as arrows, pulled straight from the field's device buffers: one instance per
// grid cell, kArrowVerticesPerCell vertices in a triangle list. The arrow starts at the cell's
// centre and points along its force, push.lengthPerForce scene units per unit of acceleration; its
// shaft is a camera-facing ribbon push.shaftWidthPixels wide (as hair.vert widens strands) and its
// head a triangle a little wider. A cell without force (or behind the eye) puts all its vertices on
// one point outside the clip volume, so its triangles are degenerate and nothing is drawn.
#include "field_arrow_bindings.glsl"

layout(location = 0) flat out vec3 vColor;

const float kHeadFraction = 0.3; // of the arrow's length

vec2 toPixels(vec4 clip) { return clip.xy / clip.w * 0.5 * camera.viewport; }

void main() {
  uint cell = uint(gl_InstanceIndex);
  uint cellCount = fieldGrid.cellsX * fieldGrid.cellsY * fieldGrid.cellsZ;
  vec3 force = cell < cellCount ? fieldForces[cell].xyz : vec3(0.0);
  uvec3 c = uvec3(cell % fieldGrid.cellsX, (cell / fieldGrid.cellsX) % fieldGrid.cellsY,
                  cell / (fieldGrid.cellsX * fieldGrid.cellsY));
  vec3 tail = fieldGrid.origin.xyz + (vec3(c) + 0.5) * fieldGrid.cellSize.xyz;
  vec3 tip = tail + force * push.lengthPerForce;
  vec4 clipTail = camera.viewProjection * vec4(tail, 1.0);
  vec4 clipTip = camera.viewProjection * vec4(tip, 1.0);
  vColor = vec3(0.0);
  if (!(dot(force, force) > 0.0) || clipTail.w <= 1e-6 || clipTip.w <= 1e-6) {
    gl_Position = vec4(0.0, 0.0, -2.0, 1.0); // degenerate and clipped
    return;
  }

  vec2 screenTail = toPixels(clipTail);
  vec2 screenTip = toPixels(clipTip);
  vec2 along = screenTip - screenTail;
  float screenLength = length(along);
  along = screenLength > 1e-6 ? along / screenLength : vec2(1.0, 0.0);
  vec2 across = vec2(-along.y, along.x);

  // Vertex -> (point on the arrow, 0 tail / 1 head base / 2 tip; signed half-width, pixels).
  float shaft = 0.5 * push.shaftWidthPixels;
  float head = max(0.2 * screenLength, 1.5 * push.shaftWidthPixels);
  const int kPoint[9] = int[9](0, 0, 1, 0, 1, 1, 1, 1, 2);
  const float kSide[9] = float[9](-1.0, 1.0, 1.0, -1.0, 1.0, -1.0, -1.0, 1.0, 0.0);
  int v = min(gl_VertexIndex, 8);
  int point = kPoint[v];
  float halfWidth = kSide[v] * (v < 6 ? shaft : head);
  vec3 world = point == 0 ? tail : (point == 1 ? mix(tail, tip, 1.0 - kHeadFraction) : tip);
  vec4 clip = camera.viewProjection * vec4(world, 1.0);
  clip.xy += across * halfWidth * (2.0 / camera.viewport) * clip.w;
  gl_Position = clip;

  float strength = clamp(length(force) * push.forceToColor, 0.0, 1.0);
  vColor = mix(vec3(1.0, 0.9, 0.1), vec3(0.95, 0.05, 0.02), strength); // yellow (weak) to red (strong)
}
