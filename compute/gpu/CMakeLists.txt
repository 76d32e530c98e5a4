# hs_gpu: the compute passes, their device buffers, and the frames that order them.
hs_module(hs_gpu PUBLIC hs_prepare hs_engine hs_shaders)
