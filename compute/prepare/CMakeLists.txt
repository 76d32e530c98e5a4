# hs_prepare: what a scene becomes before the GPU sees it (layouts, physics model, force field,
# key-frame timeline).
hs_module(hs_prepare PUBLIC hs_capture hs_io)
