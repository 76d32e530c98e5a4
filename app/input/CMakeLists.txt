# hs_input: tablet reports (HID descriptors, pen decoding, libusb and hidraw backends, recordings).
hs_module(hs_input PUBLIC hs_io PkgConfig::LIBUSB Threads::Threads)
