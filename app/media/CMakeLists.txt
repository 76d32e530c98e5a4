# hs_media: pictures and videos out (PNG, MP4 through ffmpeg).
hs_module(hs_media PUBLIC hs_io)
