find_package(GTest REQUIRED)
include(GoogleTest)

get_filename_component(HS_SHARED_DATA_DIR ${PROJECT_SOURCE_DIR}/../shared/data ABSOLUTE)

# CPU tests: no Vulkan device needed. One binary per area, each linking only what it tests.
set(HS_INPUT_TESTS HidDescriptorTest MousePenTest PenReportTest PenStrokeTest PenWindowMappingTest ReportRecordingTest)
set(HS_DOCUMENT_TESTS OrbitViewTest SceneDocumentTest)
set(HS_ENGINE_TESTS VulkanCheckTest)
set(HS_WINDOW_TESTS InputScriptTest)
function(hs_cpu_test_binary name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINK" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LINK} hs_warnings GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE HS_SHARED_DATA_DIR="${HS_SHARED_DATA_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS cpu DISCOVERY_TIMEOUT 60)
endfunction()
list(TRANSFORM HS_INPUT_TESTS PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/cpu/ OUTPUT_VARIABLE input_sources)
list(TRANSFORM input_sources APPEND .cpp)
list(TRANSFORM HS_DOCUMENT_TESTS PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/cpu/ OUTPUT_VARIABLE document_sources)
list(TRANSFORM document_sources APPEND .cpp)
list(TRANSFORM HS_ENGINE_TESTS PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/cpu/ OUTPUT_VARIABLE engine_sources)
list(TRANSFORM engine_sources APPEND .cpp)
list(TRANSFORM HS_WINDOW_TESTS PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/cpu/ OUTPUT_VARIABLE window_sources)
list(TRANSFORM window_sources APPEND .cpp)
file(GLOB compute_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpu/*.cpp)
list(REMOVE_ITEM compute_sources ${input_sources} ${document_sources} ${engine_sources} ${window_sources})
hs_cpu_test_binary(hs_cpu_tests SOURCES ${compute_sources} LINK hs_prepare hs_content hs_reference)
hs_cpu_test_binary(hs_input_tests SOURCES ${input_sources} LINK hs_input)
hs_cpu_test_binary(hs_document_tests SOURCES ${document_sources} LINK hs_document)
hs_cpu_test_binary(hs_engine_tests SOURCES ${engine_sources} LINK hs_engine)
# The window's input that needs no window or device: input scripts and the samples pen events add.
hs_cpu_test_binary(hs_window_tests SOURCES ${window_sources} LINK hs_window)

# GPU tests: one validated Vulkan context per binary (tests/gpu/GpuTest.h).
file(GLOB HS_GPU_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gpu/*.cpp)
add_executable(hs_gpu_tests ${HS_GPU_TEST_SOURCES})
target_link_libraries(hs_gpu_tests PRIVATE hs_gpu hs_reference hs_render hs_bench hs_window hs_warnings GTest::gtest)
target_compile_definitions(hs_gpu_tests PRIVATE HS_SHARED_DATA_DIR="${HS_SHARED_DATA_DIR}")
if(HAIRSKETCH_SANITIZE)
  # The Vulkan driver leaves allocations behind when the instance is destroyed and the driver is
  # unloaded; LeakSanitizer reports them from an unknown module and cannot suppress them. So the
  # GPU binary, listed at build time and run by ctest, runs without leak checks (AddressSanitizer
  # and UBSan stay on), as .ci/run runs every GPU and CLI test.
  set_target_properties(hs_gpu_tests PROPERTIES CROSSCOMPILING_EMULATOR "env;ASAN_OPTIONS=detect_leaks=0")
endif()
gtest_discover_tests(hs_gpu_tests PROPERTIES LABELS gpu DISCOVERY_TIMEOUT 60)

# The program end to end: subcommands on real files and bad input; hs_kill_at_fsync kills it in
# the middle of a save.
add_library(hs_kill_at_fsync MODULE cli/KillAtFsync.cpp)
add_test(NAME cli.commands
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:hairsketch> ${CMAKE_CURRENT_SOURCE_DIR}/cli
                 $<TARGET_FILE:hs_kill_at_fsync>)
set_tests_properties(cli.commands PROPERTIES LABELS cli TIMEOUT 900)

# `hairsketch bench --quick`: well-formed table, JSON, CSV and plot with every pass timed (not timed itself).
add_test(NAME cli.bench COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bench_test.sh $<TARGET_FILE:hairsketch>)
set_tests_properties(cli.bench PROPERTIES LABELS cli TIMEOUT 900)

# Hair past one storage binding (--max-binding-mib 1): render, play and export write the same files.
add_test(NAME cli.batches
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/batches_test.sh $<TARGET_FILE:hairsketch> ${CMAKE_CURRENT_SOURCE_DIR}/cli)
set_tests_properties(cli.batches PROPERTIES LABELS cli TIMEOUT 900)

# Real files in and out: groom import, round trip, USD read back with usd-core (skips what it lacks).
# A short soak: the demo hairstyle under random gusts and turning winds keeps its invariants.
add_test(NAME cli.soak COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/soak_test.sh $<TARGET_FILE:hairsketch>)
set_tests_properties(cli.soak PROPERTIES LABELS cli TIMEOUT 900)

add_test(NAME cli.import
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/import_test.sh $<TARGET_FILE:hairsketch>
                 ${CMAKE_CURRENT_SOURCE_DIR}/cli ${HS_SHARED_DATA_DIR})
set_tests_properties(cli.import PROPERTIES LABELS cli TIMEOUT 900)

# The sketching window under Xvfb, driven by input scripts: strokes, undo, save, SIGKILL recovery.
add_test(NAME cli.desktop
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/desktop_test.sh $<TARGET_FILE:hairsketch> ${CMAKE_CURRENT_SOURCE_DIR}/cli)
set_tests_properties(cli.desktop PROPERTIES LABELS cli TIMEOUT 900)
# Relative costs (seconds under the sanitizers here): ctest starts the longest first on a run with
# no timings of its own yet (CI's), so the command-line tests do not end the run on one core.
foreach(cost IN ITEMS commands:300 desktop:210 bench:200 soak:80 batches:70 import:30)
  string(REPLACE ":" ";" cost ${cost})
  list(GET cost 0 test)
  list(GET cost 1 seconds)
  set_tests_properties(cli.${test} PROPERTIES COST ${seconds})
endforeach()

# The folder rule is a compile error: compute/model's include path sees the model and not the
# folders above it (tests/layout/include_rule_test.sh).
add_test(NAME layout.include_rule
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layout/include_rule_test.sh ${CMAKE_CXX_COMPILER}
                 "-I$<JOIN:$<TARGET_PROPERTY:hs_model,INTERFACE_INCLUDE_DIRECTORIES>,;-I>"
         COMMAND_EXPAND_LISTS)
set_tests_properties(layout.include_rule PROPERTIES LABELS cpu TIMEOUT 60)

# Every reader's fuzz target on its seeds and on every input that once crashed or hung
# (tests/fuzz; docs/reliability.md); with HAIRSKETCH_FUZZ also the libFuzzer programs.
add_subdirectory(fuzz)
