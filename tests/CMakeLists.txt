find_package(GTest REQUIRED)
include(GoogleTest)

get_filename_component(HS_SHARED_DATA_DIR ${PROJECT_SOURCE_DIR}/../shared/data ABSOLUTE)

# CPU tests: no Vulkan device needed.
file(GLOB HS_CPU_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpu/*.cpp)
add_executable(hs_cpu_tests ${HS_CPU_TEST_SOURCES})
target_link_libraries(hs_cpu_tests PRIVATE hs_app hs_warnings GTest::gtest_main)
target_compile_definitions(hs_cpu_tests PRIVATE HS_SHARED_DATA_DIR="${HS_SHARED_DATA_DIR}")
gtest_discover_tests(hs_cpu_tests PROPERTIES LABELS cpu DISCOVERY_TIMEOUT 60)

# GPU tests: one validated Vulkan context per binary (tests/gpu/GpuTest.h).
file(GLOB HS_GPU_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gpu/*.cpp)
add_executable(hs_gpu_tests ${HS_GPU_TEST_SOURCES})
target_link_libraries(hs_gpu_tests PRIVATE hs_app hs_warnings GTest::gtest)
target_compile_definitions(hs_gpu_tests PRIVATE HS_SHARED_DATA_DIR="${HS_SHARED_DATA_DIR}")
gtest_discover_tests(hs_gpu_tests PROPERTIES LABELS gpu DISCOVERY_TIMEOUT 60)

# The program end to end: subcommands on real files and bad input.
add_test(NAME cli.commands
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:hairsketch> ${CMAKE_CURRENT_SOURCE_DIR}/cli)
set_tests_properties(cli.commands PROPERTIES LABELS cli TIMEOUT 300)

# `hairsketch bench --quick`: well-formed table, JSON, CSV and plot with every pass timed (not timed itself).
add_test(NAME cli.bench COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bench_test.sh $<TARGET_FILE:hairsketch>)
set_tests_properties(cli.bench PROPERTIES LABELS cli TIMEOUT 300)

# Real files in and out: groom import, round trip, USD read back with usd-core (skips what it lacks).
add_test(NAME cli.import
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/import_test.sh $<TARGET_FILE:hairsketch>
                 ${CMAKE_CURRENT_SOURCE_DIR}/cli ${HS_SHARED_DATA_DIR})
set_tests_properties(cli.import PROPERTIES LABELS cli TIMEOUT 300)

# The sketching window under Xvfb, driven by input scripts: strokes, undo, save, SIGKILL recovery.
add_test(NAME cli.desktop
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/desktop_test.sh $<TARGET_FILE:hairsketch> ${CMAKE_CURRENT_SOURCE_DIR}/cli)
set_tests_properties(cli.desktop PROPERTIES LABELS cli TIMEOUT 300)
