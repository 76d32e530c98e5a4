# hs_document: the sketching session without its window: the scene document (undo/redo, atomic
# saves, recovery) and the orbiting view.
hs_module(hs_document PUBLIC hs_io)
