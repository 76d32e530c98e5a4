# hs_reference: plain C++ of every kernel, linked only by the tests and the bench.
hs_module(hs_reference PUBLIC hs_prepare)
