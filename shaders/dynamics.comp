#version 460
#extension GL_GOOGLE_include_directive : require
// Mass-spring dynamics of the physical masses (§4.1): Verlet integration under gravity and the
// GSFS field, then sweeps from the pinned root that pull each segment toward its sketched direction
// in the wisp's root frame, fixed to the head (root and bend stiffness) and each mass toward its target (shape), restore
// every rest length exactly (follow the leader) and push masses out of the head with friction.
// All sub-steps of a frame run in one dispatch. One wisp per invocation.
#define HS_KERNEL_BUFFERS HS_DYNAMICS_BUFFERS
#include "dynamics_bindings.glsl"

layout(push_constant) uniform Push { DynamicsPush push; };

#include "force_field.glsl"
#include "head_sdf.glsl"

void main() {
  uint wisp = gl_GlobalInvocationID.x;
  if (wisp >= params.wispCount) return;
  uint first = wisps[wisp].firstControlPoint;
  uint count = wisps[wisp].controlPointCount;
  float dt2 = params.stepSeconds * params.stepSeconds;
  ChainFrame root = rootFrameOf(wisp); // fixed to the head

  for (uint step = 0u; step < params.subSteps; ++step) {
    for (uint sweep = 0u; sweep < push.sweeps; ++sweep) {
      // The parent of each mass is the one just placed: carried in registers, not read back.
      vec3 parent = masses[first].position.xyz;
      for (uint j = 1u; j < count; ++j) {
        MassRestGpu r = rest[first + j];
        float restLength = r.target.w;
        vec3 p;
        bool movedPrevious = sweep == 0u;
        vec3 previous;
        if (sweep == 0u) {
          // Verlet under gravity and the field, fused into the first sweep: a mass's step needs only
          // its own state, and the sweep reaches it after its parent, as when run as a loop before.
          vec3 x = masses[first + j].position.xyz;
          vec3 v = (x - masses[first + j].previous.xyz) * (1.0 - params.damping);
          vec3 a = params.gravity.xyz;
          if (params.useForceField != 0u) a += fieldForce(x);
          previous = x;
          p = x + v + a * dt2;
          vec3 direction = fromFrame(root, r.restDirection.xyz);
          float k = j == 1u ? params.rootStiffness : params.bendStiffness;
          p = p + k * (parent + restLength * direction - p);
          p = p + params.shapeStiffness * (r.target.xyz - p);
        } else {
          p = masses[first + j].position.xyz;
        }
        vec3 d = p - parent;
        float len = length(d);
        p = len > 1e-12 ? parent + (restLength / len) * d : parent + restLength * fromFrame(root, r.restDirection.xyz);
        if (params.useCollision != 0u) {
          vec3 q = pushOutOfHead(p, params.collisionMargin);
          if (q != p) {
            if (sweep != 0u) previous = masses[first + j].previous.xyz;
            previous = q - (1.0 - params.friction) * (p - previous);
            movedPrevious = true;
            p = q;
          }
        }
        if (movedPrevious) masses[first + j].previous = vec4(previous, 0.0);
        masses[first + j].position = vec4(p, 0.0);
        parent = p;
      }
    }
  }
}
