# hs_capture: pen strokes to skeleton control points (style curves, loops to helices).
hs_module(hs_capture PUBLIC hs_geometry)
