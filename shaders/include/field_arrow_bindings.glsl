// Bindings and push constants of the force-field arrow overlay (field_arrows.vert/.frag, drawn by
// app/FieldArrowRenderer). Valid as C++ and as GLSL, like hair_shared.h, which it extends without
// editing: the C++ side includes this very file, so the two sides cannot disagree.
//
// The overlay has a descriptor set of its own. The camera keeps the render pipelines' index
// (kBindingRenderCamera, the same uniform buffer as the hair); the field's grid and forces take 10
// and 11, clear of every index hair_shared.h assigns, so a reader never confuses them with the
// force field pass's or the dynamics kernel's own bindings.
#ifndef HAIRSKETCH_FIELD_ARROW_BINDINGS_GLSL
#define HAIRSKETCH_FIELD_ARROW_BINDINGS_GLSL
#include "hair_shared.h"

#ifdef __cplusplus
namespace hs::gpu {
#endif

HS_CONST uint kBindingArrowCamera = kBindingRenderCamera; // uniform CameraGpu (the renderer's)
HS_CONST uint kBindingArrowGrid = 10u;                    // uniform GridGpu (the force field's)
HS_CONST uint kBindingArrowForces = 11u;                  // vec4[] one acceleration per cell (xyz)

HS_CONST uint kArrowVerticesPerCell = 9u; // shaft: two triangles; head: one triangle

struct FieldArrowPush {
  float lengthPerForce;    // scene units of arrow per unit of acceleration
  float forceToColor;      // 1 / the acceleration drawn fully red
  float shaftWidthPixels;  // the shaft's width on screen
  float pad0;
};
HS_SIZE_CHECK(FieldArrowPush, 16);

#ifdef __cplusplus
} // namespace hs::gpu
#else
layout(std140, set = 0, binding = kBindingArrowCamera) uniform CameraBlock { CameraGpu camera; };
layout(std140, set = 0, binding = kBindingArrowGrid) uniform FieldGridBlock { GridGpu fieldGrid; };
layout(std430, set = 0, binding = kBindingArrowForces) readonly buffer ForceBuffer { vec4 fieldForces[]; };
layout(push_constant) uniform Push { FieldArrowPush push; };
#endif
#endif
