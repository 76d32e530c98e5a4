# Fuzz targets for every reader (FuzzTargets.h; docs/reliability.md). hs_fuzz_targets holds them;
# hs_fuzz_regress runs them on the kept inputs in every build (tests fuzz.<target>), and with
# HAIRSKETCH_FUZZ (clang) each is also a libFuzzer program, hs_fuzz_<target>, built by the target
# hs_fuzzers and run by scripts/fuzz.sh.
#
# InputScript.cpp is compiled here rather than linking hs_window: it needs only app/input and the
# model, and the fuzz build then compiles nothing of Vulkan, GLFW or the renderer.
add_library(hs_fuzz_targets STATIC FuzzTargets.cpp ${PROJECT_SOURCE_DIR}/app/window/InputScript.cpp)
target_include_directories(hs_fuzz_targets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           PRIVATE ${PROJECT_SOURCE_DIR}/app/window ${PROJECT_SOURCE_DIR}/tests/cpu)
target_link_libraries(hs_fuzz_targets PUBLIC hs_prepare hs_input PRIVATE hs_warnings nlohmann_json::nlohmann_json)

set(HS_FUZZ_TARGETS scene scene_prepare cyhair usc obj ply hid_descriptor pen_report recording input_script)

add_executable(hs_fuzz_regress RegressionMain.cpp)
target_link_libraries(hs_fuzz_regress PRIVATE hs_fuzz_targets hs_warnings)

# Seeds from outside tests/fuzz, by path: the CLI tests' scenes and the shared third-party files
# (absent on some machines; the driver skips what is absent).
file(GLOB HS_FUZZ_EXTRA_scene CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/cli/*.json)
set(HS_FUZZ_EXTRA_scene_prepare ${HS_FUZZ_EXTRA_scene})
set(HS_FUZZ_EXTRA_cyhair ${HS_SHARED_DATA_DIR}/Bangs_100.hair)
set(HS_FUZZ_EXTRA_obj ${HS_SHARED_DATA_DIR}/demosthenes-low-res.obj)
set(HS_FUZZ_EXTRA_ply ${HS_SHARED_DATA_DIR}/Bangs_head.ply)
# scene_prepare reads what scene reads: it shares its seeds and kept inputs.
set(HS_FUZZ_INPUTS_scene_prepare scene)
foreach(target IN LISTS HS_FUZZ_TARGETS)
  set(inputs ${HS_FUZZ_INPUTS_${target}})
  if(NOT inputs)
    set(inputs ${target})
  endif()
  add_test(NAME fuzz.${target}
           COMMAND hs_fuzz_regress ${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${inputs}
                   ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${inputs} ${HS_FUZZ_EXTRA_${target}})
  set_tests_properties(fuzz.${target} PROPERTIES LABELS cpu TIMEOUT 120)
endforeach()

if(HAIRSKETCH_FUZZ)
  add_custom_target(hs_fuzzers)
  foreach(target IN LISTS HS_FUZZ_TARGETS)
    add_executable(hs_fuzz_${target} LibFuzzerMain.cpp)
    target_compile_definitions(hs_fuzz_${target} PRIVATE HS_FUZZ_TARGET="${target}")
    target_link_libraries(hs_fuzz_${target} PRIVATE hs_fuzz_targets hs_warnings)
    target_link_options(hs_fuzz_${target} PRIVATE -fsanitize=fuzzer)
    add_dependencies(hs_fuzzers hs_fuzz_${target})
  endforeach()
endif()
