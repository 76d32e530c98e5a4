// A centripetal Catmull-Rom segment (§3.5) as a cubic in its own parameter: the spline expansion's
// per-segment coefficients. Knot spacing |P_i+1 - P_i|^0.5 (no cusps, no overshoot loops). The
// segment from p1 to p2, with neighbours p0 and p3, over knots t0 = 0, t1, t2, t3, is the curve of
// the Barry-Goldman pyramid (reference::splineExpand evaluates that one, point by point); written in
// Hermite form, with the tangents at p1 and p2 scaled to the segment's knot span, it is
//   c(u) = a + u (b + u (c + u d)),  u = (t - t1) / (t2 - t1) in [0, 1],
// so each render point costs three multiply-adds and the segment's divisions are done once.
#ifndef HAIRSKETCH_CATMULL_ROM_GLSL
#define HAIRSKETCH_CATMULL_ROM_GLSL

// The knot spacing between two control points (kept above 0 for coincident points).
float knotInterval(vec3 a, vec3 b) { return max(sqrt(length(b - a)), 1e-6); }

struct CubicSegment {
  vec3 a, b, c, d;
};

// The segment from p1 to p2 given the knot intervals d01 = knotInterval(p0, p1), d12, d23.
CubicSegment catmullRomSegment(vec3 p0, vec3 p1, vec3 p2, vec3 p3, float d01, float d12, float d23) {
  // Tangents at p1 and p2 of the non-uniform Catmull-Rom spline, times (t2 - t1).
  vec3 chord = p2 - p1;
  vec3 m1 = d12 * ((p1 - p0) / d01 - (p2 - p0) / (d01 + d12)) + chord;
  vec3 m2 = chord + d12 * ((p3 - p2) / d23 - (p3 - p1) / (d12 + d23));
  CubicSegment s;
  s.a = p1;
  s.b = m1;
  s.c = 3.0 * chord - 2.0 * m1 - m2;
  s.d = m1 + m2 - 2.0 * chord;
  return s;
}

vec3 pointOn(CubicSegment s, float u) { return s.a + u * (s.b + u * (s.c + u * s.d)); }

#endif
