# hs_geometry: heads, meshes, distance grids, the scalp patch.
hs_module(hs_geometry PUBLIC hs_model hs_shaders)
