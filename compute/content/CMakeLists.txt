# hs_content: the built-in demo hairstyle and synthetic hairstyles of any size.
hs_module(hs_content PUBLIC hs_capture hs_io)
