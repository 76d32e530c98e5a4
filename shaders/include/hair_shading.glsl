// Kajiya-Kay hair shading, shared by every strand primitive: diffuse from the sine of the
// tangent-light angle, a white primary highlight and a coloured secondary one shifted along the
// strand, darker toward the root where the hair is dense, and a small per-strand brightness
// variation. Needs render_bindings.glsl (camera, shading) and hash.glsl.
#ifndef HAIRSKETCH_HAIR_SHADING_GLSL
#define HAIRSKETCH_HAIR_SHADING_GLSL

float kajiyaKaySpecular(vec3 tangent, vec3 halfway, float shift, float power) {
  float th = dot(tangent, halfway) + shift;
  return pow(max(sqrt(max(0.0, 1.0 - th * th)), 0.0), power);
}

// The colour of strand `strand` at `world`, a fraction `along` of the way from root to tip, with
// unit `tangent`.
vec3 hairColor(vec3 tangent, vec3 world, float along, uint strand) {
  vec3 light = normalize(camera.lightDir.xyz);
  vec3 view = normalize(camera.eye.xyz - world);
  vec3 halfway = normalize(light + view);

  float tl = dot(tangent, light);
  float diffuse = sqrt(max(0.0, 1.0 - tl * tl));
  float variation = 0.85 + 0.3 * unitFloat(pcgHash(strand));
  vec3 base = mix(shading.rootColor.rgb, shading.tipColor.rgb, along) * variation;
  float depthShade = mix(0.7, 1.0, smoothstep(0.0, 0.25, along));

  float primary = kajiyaKaySpecular(tangent, halfway, 0.0, shading.specularPower);
  float secondary = kajiyaKaySpecular(tangent, halfway, shading.secondaryShift, shading.specularPower * 0.5);
  return base * depthShade * (0.35 + 0.75 * diffuse) +
         shading.specularStrength * (0.5 * primary * vec3(1.0) + 0.6 * secondary * base) * depthShade;
}

#endif
