# hs_model: the scene and its parts as plain data (no JSON, no Vulkan), and the parameter ranges.
hs_module(hs_model PUBLIC glm::glm)
