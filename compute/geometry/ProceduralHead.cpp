// The built-in head: a smooth signed distance field assembled from ellipsoids and capsules
// (cranium, brow, eye sockets and eyes, nose, cheekbones, lips, jaw and chin, ears, neck), meshed
// once by radial projection from a point inside it. It exists so that the tool works, and every
// test has a realistic scalp to fit, without any file on disk.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "Head.h"

namespace hs::compute {
namespace {

// Approximate ellipsoid distance (Quilez): exact on the surface, a close bound near it, which is
// all a signed distance here needs.
float ellipsoid(glm::vec3 p, glm::vec3 center, glm::vec3 radii) {
  const glm::vec3 q = p - center;
  const float k0 = glm::length(q / radii);
  const float k1 = glm::length(q / (radii * radii));
  if (k1 < 1e-12f) {
    return -std::min(radii.x, std::min(radii.y, radii.z));
  }
  return k0 * (k0 - 1.0f) / k1;
}

// Capsule whose radius varies linearly from ra at a to rb at b (a "rounded cone" approximated
// by interpolating the radius at the closest point on the axis; fine for gentle tapers).
float capsule(glm::vec3 p, glm::vec3 a, glm::vec3 b, float ra, float rb) {
  const glm::vec3 ab = b - a;
  const float h = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0f, 1.0f);
  return glm::length(p - a - h * ab) - (ra + (rb - ra) * h);
}

float sphere(glm::vec3 p, glm::vec3 center, float radius) { return glm::length(p - center) - radius; }

// Polynomial smooth minimum: blends two surfaces over a band of width k, so that features grow
// out of each other like flesh instead of meeting in creases.
float smoothUnion(float a, float b, float k) {
  const float h = std::max(k - std::abs(a - b), 0.0f) / k;
  return std::min(a, b) - h * h * k * 0.25f;
}

float smoothSubtract(float a, float b, float k) { return -smoothUnion(-a, b, k); }

// Mirror so that paired features (eyes, ears, cheekbones) are written once, for the +x side.
glm::vec3 mirrorX(glm::vec3 p) { return {std::abs(p.x), p.y, p.z}; }

constexpr glm::vec3 kCraniumCenter{0.0f, 0.045f, -0.012f};
constexpr glm::vec3 kCraniumRadii{0.074f, 0.092f, 0.098f};
constexpr float kNeckCut = -0.18f; // the neck ends in a flat cut here
// Meshing rays start here: inside the head, level with the cheekbones, so that the face, the
// crown, the ears and the neck are all seen from inside without overhangs worth speaking of.
constexpr glm::vec3 kMeshCenter{0.0f, -0.005f, -0.005f};

float headDistance(glm::vec3 p) {
  const glm::vec3 m = mirrorX(p);

  // Skull: a front-back elongated cranium with a slight occipital bulge.
  float d = ellipsoid(p, kCraniumCenter, kCraniumRadii);
  d = smoothUnion(d, ellipsoid(p, {0.0f, 0.015f, -0.045f}, {0.062f, 0.062f, 0.068f}), 0.02f);

  // Face mass: the maxilla and cheeks, narrowing into the jaw line and the chin.
  d = smoothUnion(d, ellipsoid(p, {0.0f, -0.025f, 0.022f}, {0.056f, 0.062f, 0.066f}), 0.03f);
  d = smoothUnion(d, capsule(m, {0.050f, -0.040f, -0.010f}, {0.018f, -0.090f, 0.060f}, 0.016f, 0.013f),
                  0.025f);
  d = smoothUnion(d, ellipsoid(p, {0.0f, -0.087f, 0.066f}, {0.026f, 0.019f, 0.022f}), 0.02f);

  // Cheekbones and the brow ridge over the eyes.
  d = smoothUnion(d, ellipsoid(m, {0.044f, -0.002f, 0.058f}, {0.022f, 0.014f, 0.022f}), 0.02f);
  d = smoothUnion(d, capsule(m, {0.0f, 0.034f, 0.083f}, {0.046f, 0.030f, 0.066f}, 0.010f, 0.009f),
                  0.015f);

  // Eye sockets, then the eyeballs sitting in them.
  d = smoothSubtract(d, ellipsoid(m, {0.031f, 0.012f, 0.090f}, {0.020f, 0.0135f, 0.019f}), 0.010f);
  d = smoothUnion(d, sphere(m, {0.031f, 0.011f, 0.066f}, 0.0125f), 0.004f);

  // Nose: a bridge widening to the tip, and the wings of the nostrils.
  d = smoothUnion(d, capsule(p, {0.0f, 0.024f, 0.083f}, {0.0f, -0.018f, 0.101f}, 0.006f, 0.0095f),
                  0.010f);
  d = smoothUnion(d, sphere(p, {0.0f, -0.021f, 0.100f}, 0.0105f), 0.008f);
  d = smoothUnion(d, sphere(m, {0.0125f, -0.026f, 0.091f}, 0.008f), 0.006f);

  // Lips: two rolls whose blend leaves the line of the mouth between them.
  d = smoothUnion(d, ellipsoid(p, {0.0f, -0.048f, 0.083f}, {0.021f, 0.0070f, 0.011f}), 0.008f);
  d = smoothUnion(d, ellipsoid(p, {0.0f, -0.060f, 0.080f}, {0.019f, 0.0075f, 0.011f}), 0.008f);

  // Ears: flattened ovals standing off the sides, with a hollow for the concha.
  d = smoothUnion(d, ellipsoid(m, {0.074f, 0.004f, -0.014f}, {0.011f, 0.031f, 0.019f}), 0.008f);
  d = smoothSubtract(d, ellipsoid(m, {0.086f, -0.002f, -0.010f}, {0.006f, 0.015f, 0.010f}), 0.004f);

  // Neck, cut flat below.
  d = smoothUnion(d, capsule(p, {0.0f, -0.040f, -0.030f}, {0.0f, -0.40f, -0.020f}, 0.050f, 0.052f),
                  0.05f);
  d = smoothSubtract(d, p.y - kNeckCut, 0.01f);
  return d;
}

class ProceduralHead final : public Head {
public:
  ProceduralHead() {
    mSkull.center = kCraniumCenter;
    mSkull.up = {0.0f, 1.0f, 0.0f};
    mSkull.front = {0.0f, 0.0f, 1.0f};
    mSkull.radius = (kCraniumRadii.x + kCraniumRadii.y + kCraniumRadii.z) / 3.0f;
    mDescription = "built-in head";
    // The same mesh every time: meshed once (about 0.3 s), copied into each head after that (a
    // window prepares its scene again after every edit).
    static const Mesh mesh = buildMesh();
    mMesh = mesh;
  }

  float signedDistance(glm::vec3 p) const override { return headDistance(p); }

private:
  // The outermost surface crossing along a ray from kMeshCenter: sphere tracing inward from
  // outside the head, then bisection. Coming from outside means an ear overhang is wrapped over
  // instead of producing a fold.
  static float surfaceAlong(glm::vec3 direction) {
    constexpr float kFar = 0.35f;
    float outside = kFar;
    float t = kFar;
    for (int i = 0; i < 200 && t > 0.0f; ++i) {
      const float d = headDistance(kMeshCenter + t * direction);
      if (d < 0.0f) {
        break;
      }
      outside = t;
      t -= std::max(d, 2e-4f);
    }
    float inside = std::max(t, 0.0f);
    for (int i = 0; i < 24; ++i) {
      const float mid = 0.5f * (inside + outside);
      (headDistance(kMeshCenter + mid * direction) < 0.0f ? inside : outside) = mid;
    }
    return 0.5f * (inside + outside);
  }

  Mesh buildMesh() const {
    Mesh mesh;
    // Latitude-longitude grid around the y axis with a single vertex at each pole.
    constexpr int kRings = 160;   // latitude bands, pole to pole
    constexpr int kSegments = 320; // longitude
    constexpr float kPi = std::numbers::pi_v<float>;
    auto direction = [&](int ring, int segment) {
      const float theta = kPi * static_cast<float>(ring) / static_cast<float>(kRings);
      const float phi = 2.0f * kPi * static_cast<float>(segment) / static_cast<float>(kSegments);
      return glm::vec3(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
    };
    std::vector<glm::vec3>& positions = mesh.positions;
    positions.push_back(kMeshCenter + surfaceAlong({0.0f, 1.0f, 0.0f}) * glm::vec3(0.0f, 1.0f, 0.0f));
    for (int ring = 1; ring < kRings; ++ring) {
      for (int segment = 0; segment < kSegments; ++segment) {
        const glm::vec3 dir = direction(ring, segment);
        positions.push_back(kMeshCenter + surfaceAlong(dir) * dir);
      }
    }
    positions.push_back(kMeshCenter + surfaceAlong({0.0f, -1.0f, 0.0f}) * glm::vec3(0.0f, -1.0f, 0.0f));

    const auto ringVertex = [&](int ring, int segment) {
      return static_cast<std::uint32_t>(1 + (ring - 1) * kSegments + (segment % kSegments));
    };
    const auto bottom = static_cast<std::uint32_t>(positions.size() - 1);
    std::vector<std::uint32_t>& indices = mesh.indices;
    // Counter-clockwise seen from outside, so that the triangle normals point out of the head.
    for (int segment = 0; segment < kSegments; ++segment) {
      indices.insert(indices.end(), {0u, ringVertex(1, segment), ringVertex(1, segment + 1)});
    }
    for (int ring = 1; ring + 1 < kRings; ++ring) {
      for (int segment = 0; segment < kSegments; ++segment) {
        const std::uint32_t a = ringVertex(ring, segment);
        const std::uint32_t b = ringVertex(ring, segment + 1);
        const std::uint32_t c = ringVertex(ring + 1, segment);
        const std::uint32_t e = ringVertex(ring + 1, segment + 1);
        indices.insert(indices.end(), {a, c, e, a, e, b});
      }
    }
    for (int segment = 0; segment < kSegments; ++segment) {
      indices.insert(indices.end(), {bottom, ringVertex(kRings - 1, segment + 1), ringVertex(kRings - 1, segment)});
    }

    // Normals from the field rather than the facets: smooth, and exact where the facets are coarse.
    mesh.normals.resize(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i) {
      mesh.normals[i] = gradient(positions[i]);
    }
    return mesh;
  }
};

} // namespace

std::unique_ptr<Head> makeProceduralHead() { return std::make_unique<ProceduralHead>(); }

} // namespace hs::compute
