// The GSFS force field seen by a mass (§4.1.2): the force of the cell that contains the point,
// zero outside the grid. Cells are indexed (z * cellsY + y) * cellsX + x, as force_field.comp
// writes them.
//
// The INCLUDING shader declares, at bindings of its own set:
//   a uniform block with a member `GridGpu fieldGrid;` (dynamics.comp: kBindingDynamicsFieldGrid), and
//   a texel buffer `samplerBuffer fieldForces` of vec4 texels (one acceleration per cell, xyz).
// The CPU twin is reference/ForceFieldReference.cpp, fieldForce().
#ifndef HAIRSKETCH_FORCE_FIELD_GLSL
#define HAIRSKETCH_FORCE_FIELD_GLSL

vec3 fieldForce(vec3 p) {
  vec3 cell = (p - fieldGrid.origin.xyz) / fieldGrid.cellSize.xyz;
  // Written so that NaN fails the test too (no mass position is ever "inside" because of NaN).
  if (!(cell.x >= 0.0 && cell.y >= 0.0 && cell.z >= 0.0 && cell.x < float(fieldGrid.cellsX) &&
        cell.y < float(fieldGrid.cellsY) && cell.z < float(fieldGrid.cellsZ)))
    return vec3(0.0);
  uvec3 c = min(uvec3(cell), uvec3(fieldGrid.cellsX, fieldGrid.cellsY, fieldGrid.cellsZ) - uvec3(1u));
  return texelFetch(fieldForces, int((c.z * fieldGrid.cellsY + c.y) * fieldGrid.cellsX + c.x)).xyz;
}

#endif
