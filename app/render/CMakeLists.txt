# hs_render: the renderer, the offline frame (compute + render in one command buffer), device choice.
hs_module(hs_render PUBLIC hs_gpu)
