#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require
// Mass-spring dynamics of the physical masses (§4.1): Verlet integration under gravity and the
// GSFS field, then sweeps from the pinned root that pull each segment toward its sketched direction
// in the wisp's root frame, fixed to the head (root and bend stiffness) and each mass toward its
// target (shape), restore every rest length exactly (follow the leader) and push masses out of the
// head with friction (the head sampled once a sub-step, in its first sweep: one Newton step toward
// the margin, and the distance linearized there for the sweeps after it). All sub-steps of a frame run in one dispatch; then the skeleton's control
// points are rebuilt from the masses (§4.1.1): mass + frame * detail vector, with the frames carried
// along the current mass chain, so waves and curls ride on the swinging chain; and the skeleton
// frames the strand formation carries imitator offsets in can be taken along the rebuilt control
// points (kSkeletonFrames; skeleton_frames.glsl, as skeleton_frames.comp does). One wisp per
// invocation.
//
// The chain lives in registers for the whole frame: its masses and rest data are fetched once (as
// vec4 texels, gathered for 8 invocations at once on lavapipe), the rest directions turned into
// world space once (the root frame is fixed to the head), and the masses stored once at the end. Loops over the chain are unrolled over kChainMasses, a
// specialization constant the pass sets to the longest chain it runs (DynamicsPass), so every
// array index is a constant (no local array indexed in a loop: ../shared/LAVAPIPE.md). The first
// sweep of a sub-step, which also takes the Verlet step, is written apart from the others, so
// later sweeps do not carry it.
#define HS_KERNEL_BUFFERS HS_DYNAMICS_BUFFERS
#include "dynamics_bindings.glsl"

layout(constant_id = 1) const uint kChainMasses = 64u;
// 1: the skeleton frames are taken here too (the hybrid, DynamicsPass), so no skeleton-frames
// pass follows; physics leaves them to skeleton_frames.comp, cheaper over many chains.
layout(constant_id = 2) const uint kSkeletonFrames = 0u;

layout(push_constant) uniform Push { DynamicsPush push; };

#include "force_field.glsl"
#include "head_sdf.glsl"
#include "scalp_patch.glsl"
#include "skeleton_frames.glsl"

// Back at `restLength` from its parent, along the line from the parent (an outside point) to q,
// where a push put it: a hard gust into the head does not stretch the strand.
vec3 keptAt(vec3 p, vec3 q, vec3 parent, float restLength) {
  if (q == p) return p;
  vec3 d = q - parent;
  float len = length(d);
  return len > 1e-12 ? parent + (restLength / len) * d : q;
}

// A mass stepped out of the head (stepOutOfHead: one sample, one Newton step at most) and kept at
// its length; `tangent` is the head's distance linearized at p, d(x) ~ dot(tangent.xyz, x) + tangent.w.
vec3 keptOut(vec3 p, vec3 parent, float restLength, out vec4 tangent) {
  return keptAt(p, stepOutOfHead(p, params.collisionMargin, tangent), parent, restLength);
}

// The step along the stored gradient g that takes the linearized distance from `distance` to the
// margin, aimed 1e-4 of the margin past it so that a mass that landed is not pushed again by the
// next sweep's rounding; the slope taken as at least kHeadMinSlope (pushOutOfHead), so a flat
// spot cannot throw a mass far. `slope2` is |g|^2.
float planeStep(float distance, float slope2) {
  return (1.0001 * params.collisionMargin - distance) / max(slope2, kHeadMinSlope * kHeadMinSlope);
}

void main() {
  uint wisp = gl_GlobalInvocationID.x;
  if (wisp >= params.wispCount) return;
  uint first = wisps[wisp].firstControlPoint;
  uint count = min(wisps[wisp].controlPointCount, kChainMasses);
  float dt2 = params.stepSeconds * params.stepSeconds;
  ChainFrame root = rootFrameOf(wisp); // fixed to the head
  bool collide = params.useCollision != 0u;
  bool field = params.useForceField != 0u && push.field != 0u;
  float keep = 1.0 - params.damping;
  float slide = 1.0 - params.friction;

  // Per mass: position, previous position, rest direction in world space, target, rest length.
  float px[kChainMasses], py[kChainMasses], pz[kChainMasses];
  float qx[kChainMasses], qy[kChainMasses], qz[kChainMasses];
  float dx[kChainMasses], dy[kChainMasses], dz[kChainMasses];
  float tx[kChainMasses], ty[kChainMasses], tz[kChainMasses], rl[kChainMasses];
  // The head's distance linearized where the sub-step's first sweep last sampled it (keptOut).
  float hx[kChainMasses], hy[kChainMasses], hz[kChainMasses], hw[kChainMasses];
  [[unroll]] for (uint j = 0u; j < kChainMasses; ++j) {
    vec3 p = vec3(0.0), q = vec3(0.0), d = vec3(0.0), t = vec3(0.0);
    float l = 0.0;
    if (j < count) {
      int mass = int(2u * (first + j)), record = int(3u * (first + j)); // MassGpu, MassRestGpu in vec4s
      vec4 target = texelFetch(rest, record);
      p = texelFetch(massTexels, mass).xyz;
      q = texelFetch(massTexels, mass + 1).xyz;
      d = fromFrame(root, texelFetch(rest, record + 1).xyz);
      t = target.xyz;
      l = target.w;
    }
    px[j] = p.x, py[j] = p.y, pz[j] = p.z;
    qx[j] = q.x, qy[j] = q.y, qz[j] = q.z;
    dx[j] = d.x, dy[j] = d.y, dz[j] = d.z;
    tx[j] = t.x, ty[j] = t.y, tz[j] = t.z, rl[j] = l;
    hx[j] = 0.0, hy[j] = 0.0, hz[j] = 0.0, hw[j] = 0.0;
  }

  uint steps = push.sweeps > 0u ? params.subSteps : 0u; // no sweep: no step, as the reference
  for (uint step = 0u; step < steps; ++step) {
    // Sweep 0: Verlet under gravity and the field, fused into the sweep (a mass's step needs only
    // its own state, and the sweep reaches it after its parent), the stiffness pulls, the length
    // and the head.
    [[unroll]] for (uint j = 1u; j < kChainMasses; ++j) {
      if (j < count) {
        vec3 parent = vec3(px[j - 1u], py[j - 1u], pz[j - 1u]);
        vec3 x = vec3(px[j], py[j], pz[j]);
        vec3 direction = vec3(dx[j], dy[j], dz[j]);
        vec3 v = (x - vec3(qx[j], qy[j], qz[j])) * keep;
        vec3 a = params.gravity.xyz;
        if (field) a += fieldForce(x);
        vec3 previous = x;
        vec3 p = x + v + a * dt2;
        float k = j == 1u ? params.rootStiffness : params.bendStiffness;
        p = p + k * (parent + rl[j] * direction - p);
        p = p + params.shapeStiffness * (vec3(tx[j], ty[j], tz[j]) - p);
        vec3 d = p - parent;
        float len = length(d);
        p = len > 1e-12 ? parent + (rl[j] / len) * d : parent + rl[j] * direction;
        if (collide) {
          vec4 tangent;
          vec3 q = keptOut(p, parent, rl[j], tangent);
          hx[j] = tangent.x, hy[j] = tangent.y, hz[j] = tangent.z, hw[j] = tangent.w;
          if (q != p) {
            previous = q - slide * (p - previous);
            p = q;
          }
        }
        px[j] = p.x, py[j] = p.y, pz[j] = p.z;
        qx[j] = previous.x, qy[j] = previous.y, qz[j] = previous.z;
      }
    }
    // The other sweeps: the length, and the head as sweep 0 linearized it (one Newton step to the
    // margin, exact for the linearized distance). They move a mass far less than the sweep that
    // takes the step, so the head's curvature over that move is left out (the physics invariants
    // hold: nothing inside the head, lengths kept; PhysicsInvariants). Written without a branch:
    // lavapipe runs every branch's body, and stores each value it sets through the lanes' mask.
    for (uint sweep = 1u; sweep < push.sweeps; ++sweep) {
      [[unroll]] for (uint j = 1u; j < kChainMasses; ++j) {
        vec3 parent = vec3(px[j - 1u], py[j - 1u], pz[j - 1u]);
        vec3 p = vec3(px[j], py[j], pz[j]);
        vec3 d = p - parent;
        float len = length(d);
        p = mix(parent + rl[j] * vec3(dx[j], dy[j], dz[j]), parent + (rl[j] / len) * d, bvec3(len > 1e-12));
        vec3 g = vec3(hx[j], hy[j], hz[j]);
        float distance = dot(g, p) + hw[j];
        float slope2 = dot(g, g);
        bool inside = collide && distance < params.collisionMargin && slope2 > 0.0;
        vec3 q = mix(p, p + planeStep(distance, slope2) * g, bvec3(inside));
        vec3 e = q - parent;
        float l = length(e);
        q = mix(q, parent + (rl[j] / l) * e, bvec3(q != p && l > 1e-12));
        bool moved = q != p;
        vec3 previous = q - slide * (p - vec3(qx[j], qy[j], qz[j]));
        bool live = j < count;
        p = mix(vec3(px[j], py[j], pz[j]), mix(p, q, bvec3(moved)), bvec3(live));
        bool slid = live && moved;
        qx[j] = slid ? previous.x : qx[j], qy[j] = slid ? previous.y : qy[j], qz[j] = slid ? previous.z : qz[j];
        px[j] = p.x, py[j] = p.y, pz[j] = p.z;
      }
    }
  }

  // The root mass is pinned: every other mass is stored once. Each control point is its mass plus
  // its detail vector in the frame carried to it.
  ChainFrame frame = root;
  [[unroll]] for (uint j = 0u; j < kChainMasses; ++j) {
    if (j < count) {
      vec3 p = vec3(px[j], py[j], pz[j]);
      if (j > 0u) {
        masses[first + j] = MassGpu(vec4(p, 0.0), vec4(qx[j], qy[j], qz[j], 0.0));
        frame = advance(frame, vec3(px[j - 1u], py[j - 1u], pz[j - 1u]), p);
      }
      vec3 detail = texelFetch(rest, int(3u * (first + j)) + 2).xyz;
      controlPoints[first + j].position = vec4(p + fromFrame(frame, detail), 1.0);
    }
  }

  // The skeleton frames along the control points just written (read back: this invocation's own
  // writes), one point behind the walk so that each point's neighbour after it is known. Only the
  // hybrid's few chains take this path, so a loop that is not unrolled, reading the points back,
  // costs little and keeps the kernel small.
  if (kSkeletonFrames == 0u) return;
  vec3 surfaceNormal = skeletonRootNormal(wisps[wisp].rootUV);
  vec3 c1 = controlPoints[first].position.xyz;
  vec3 c0 = c1;
  vec3 tangent = vec3(0.0), normal = vec3(0.0);
  for (uint j = 1u; j <= count; ++j) {
    // Point j (the last point repeated past the end: a tangent at the tip from the point before it).
    vec3 c = j < count ? controlPoints[first + j].position.xyz : c1;
    vec3 nextTangent = skeletonTangent(c0, c);
    if (j == 1u) {
      normal = skeletonRootFrameNormal(nextTangent, surfaceNormal);
    } else {
      normal = skeletonCarriedNormal(tangent, normal, c1 - c0, nextTangent);
    }
    tangent = nextTangent;
    frames[first + j - 1u] = skeletonFrame(tangent, normal);
    c0 = c1;
    c1 = c;
  }
}
