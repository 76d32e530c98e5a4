# The hair system as host-side objects, one target per folder, in dependency order:
# model <- geometry <- {io, capture} <- prepare <- gpu, and content on capture and io.
# Only gpu/ links Vulkan (hs_engine); nothing here links the CPU reference (../reference/).
add_subdirectory(model)
add_subdirectory(geometry)
add_subdirectory(io)
add_subdirectory(capture)
add_subdirectory(prepare)
add_subdirectory(content)
add_subdirectory(gpu)
