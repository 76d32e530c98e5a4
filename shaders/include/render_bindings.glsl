// Resources of the render pipelines, from the binding indices in hair_shared.h.
#ifndef HAIRSKETCH_RENDER_BINDINGS_GLSL
#define HAIRSKETCH_RENDER_BINDINGS_GLSL
#include "hair_shared.h"

layout(std140, set = 0, binding = kBindingRenderCamera) uniform CameraBlock { CameraGpu camera; };
layout(std140, set = 0, binding = kBindingRenderShading) uniform ShadingBlock { HairShadingGpu shading; };
#endif
