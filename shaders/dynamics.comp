#version 460
#extension GL_GOOGLE_include_directive : require
// Mass-spring dynamics of the physical masses (§4.1): Verlet integration under gravity and the
// GSFS field, then sweeps from the pinned root that pull each segment toward its sketched direction
// in the wisp's root frame, fixed to the head (root and bend stiffness) and each mass toward its target (shape), restore
// every rest length exactly (follow the leader) and push masses out of the head with friction.
// All sub-steps of a frame run in one dispatch. One wisp per invocation.
#include "dynamics_bindings.glsl"

layout(std140, set = 0, binding = kBindingDynamicsSdfGrid) uniform SdfGridBlock { GridGpu sdfGrid; };
layout(std430, set = 0, binding = kBindingDynamicsSdfValues) readonly buffer SdfValues { float sdfValues[]; };
layout(std140, set = 0, binding = kBindingDynamicsFieldGrid) uniform FieldGridBlock { GridGpu fieldGrid; };
layout(std430, set = 0, binding = kBindingDynamicsFieldForces) readonly buffer FieldForces { vec4 fieldForces[]; };
layout(push_constant) uniform Push { uint sweeps; } push;

#include "force_field.glsl"
#include "head_sdf.glsl"

void main() {
  uint wisp = gl_GlobalInvocationID.x;
  if (wisp >= params.wispCount) return;
  uint first = wisps[wisp].firstControlPoint;
  uint count = wisps[wisp].controlPointCount;
  float dt2 = params.stepSeconds * params.stepSeconds;

  for (uint step = 0u; step < params.subSteps; ++step) {
    for (uint j = 1u; j < count; ++j) {
      vec3 x = masses[first + j].position.xyz;
      vec3 v = (x - masses[first + j].previous.xyz) * (1.0 - params.damping);
      vec3 a = params.gravity.xyz;
      if (params.useForceField != 0u) a += fieldForce(x);
      masses[first + j].previous = vec4(x, 0.0);
      masses[first + j].position = vec4(x + v + a * dt2, 0.0);
    }
    ChainFrame root = rootFrameOf(wisp);
    for (uint sweep = 0u; sweep < push.sweeps; ++sweep) {
      for (uint j = 1u; j < count; ++j) {
        vec3 parent = masses[first + j - 1u].position.xyz;
        MassRestGpu r = rest[first + j];
        float restLength = r.target.w;
        vec3 direction = fromFrame(root, r.restDirection.xyz);
        vec3 p = masses[first + j].position.xyz;
        if (sweep == 0u) {
          float k = j == 1u ? params.rootStiffness : params.bendStiffness;
          p = p + k * (parent + restLength * direction - p);
          p = p + params.shapeStiffness * (r.target.xyz - p);
        }
        vec3 d = p - parent;
        float len = length(d);
        p = len > 1e-12 ? parent + (restLength / len) * d : parent + restLength * direction;
        if (params.useCollision != 0u) {
          vec3 q = pushOutOfHead(p, params.collisionMargin);
          if (q != p) {
            vec3 previous = masses[first + j].previous.xyz;
            masses[first + j].previous = vec4(q - (1.0 - params.friction) * (p - previous), 0.0);
            p = q;
          }
        }
        masses[first + j].position = vec4(p, 0.0);
      }
    }
  }
}
