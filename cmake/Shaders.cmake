# hs_add_shaders(TARGET <name> SOURCES <file.comp|.vert|.frag>...)
#
# Compiles each GLSL source with glslangValidator into a C++ header in the build tree
# (uint32_t array named <stem>_<stage>_spv), validates the SPIR-V with spirv-val, and makes an
# INTERFACE library <name> whose include directory holds the headers. Include dependencies are
# tracked through glslangValidator's depfile, so editing shaders/include/*.h rebuilds the users.
function(hs_add_shaders)
  cmake_parse_arguments(ARG "" "TARGET" "SOURCES" ${ARGN})
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/spirv)
  file(MAKE_DIRECTORY ${out_dir}/spirv)
  set(headers)
  foreach(src ${ARG_SOURCES})
    get_filename_component(abs ${src} ABSOLUTE)
    get_filename_component(stem ${src} NAME_WE)
    get_filename_component(ext ${src} EXT)
    string(SUBSTRING ${ext} 1 -1 stage)
    set(var ${stem}_${stage}_spv)
    set(spv ${out_dir}/spirv/${stem}.${stage}.spv)
    set(hdr ${out_dir}/spirv/${stem}_${stage}.h)
    add_custom_command(
      OUTPUT ${hdr}
      COMMAND Vulkan::glslangValidator -V --target-env vulkan1.2 -I${CMAKE_CURRENT_SOURCE_DIR}/include
              -o ${spv} ${abs}
      COMMAND ${SPIRV_VAL} --target-env vulkan1.2 ${spv}
      COMMAND Vulkan::glslangValidator -V --target-env vulkan1.2 -I${CMAKE_CURRENT_SOURCE_DIR}/include
              --depfile ${hdr}.d --vn ${var} -o ${hdr} ${abs}
      DEPENDS ${abs}
      DEPFILE ${hdr}.d
      COMMENT "GLSL ${stem}.${stage} -> SPIR-V (validated)"
      VERBATIM)
    list(APPEND headers ${hdr})
  endforeach()
  add_custom_target(${ARG_TARGET}_build DEPENDS ${headers})
  add_library(${ARG_TARGET} INTERFACE)
  add_dependencies(${ARG_TARGET} ${ARG_TARGET}_build)
  target_include_directories(${ARG_TARGET} INTERFACE ${out_dir} ${CMAKE_CURRENT_SOURCE_DIR}/include)
endfunction()
