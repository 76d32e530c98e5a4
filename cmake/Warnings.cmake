# hs_warnings: an interface target that every project target links for one set of warnings.
add_library(hs_warnings INTERFACE)
target_compile_options(hs_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual -Wno-missing-field-initializers -Werror=return-type>)
