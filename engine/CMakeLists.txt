# hs_engine: Vulkan only, no hair vocabulary.
hs_module(hs_engine PUBLIC Vulkan::Vulkan)
