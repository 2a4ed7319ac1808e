# MRCR engine: multi-robot clutter removal planning (Tang, Han, Yu).
# One static library per layer (README.md "Layout": the table says which folders each layer
# holds and which layers and libraries it may use; tools/scripts/check-layers.py, ctest
# `layers:includes`, fails on an include or a mrcr_layer line below that disagrees with it).
cmake_minimum_required(VERSION 3.25)
project(mrcr VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()


# ccache (Debian's package, installed by tools/scripts/install-deps.sh) when present: rebuilds of
# unchanged translation units (and of a fresh clone of a tree built before) come from its cache.
find_program(MRCR_CCACHE ccache)
# The sloppiness: ccache caches units built with a precompiled header (MRCR_PCH below) only when
# told that the header's timestamp and macros may be ignored (it still hashes its contents).
if(MRCR_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_SLOPPINESS=pch_defines,time_macros
      ${MRCR_CCACHE})
endif()

set(MRCR_SANITIZE "" CACHE STRING "'' | address | thread")
if(MRCR_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
elseif(MRCR_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
# Warnings are defects: the gate's presets (release, asan, tsan, fuzz) make them errors; a
# developer trying a newer compiler can turn that off with -DMRCR_WERROR=OFF.
option(MRCR_WERROR "Treat compiler warnings as errors (ON in the gate's presets)" OFF)
add_compile_options(-Wall -Wextra -Wpedantic $<$<BOOL:${MRCR_WERROR}>:-Werror>)
# Unity builds (ON in the gate's presets: several .cpp files compiled as one unit, which halves
# to thirds the CPU of the build) make GCC see each .cpp as an included header, and it then warns
# that a class of that file has a member of an anonymous-namespace type (-Wsubobject-linkage):
# right for headers, a false positive for a .cpp file (clang has no such warning).
if(CMAKE_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-subobject-linkage)
endif()
# Boost 1.74's Boost.Math, reached through Boost.Geometry, includes Boost's own deprecated
# <boost/detail/no_exceptions_support.hpp>, which prints a #pragma message in every such unit.
add_compile_definitions(BOOST_ALLOW_DEPRECATED_HEADERS)

# Precompiled headers (OFF: measured, not yet safe under -Werror). Catch2 and CLI11 (with json
# and Eigen) precompiled for the tests and the CLI save about 1.5 s of CPU per test unit; the
# libraries gain nothing (their cost is instantiating json and Eigen code, and loading a 150 MB
# header costs more than parsing). But with the header precompiled, GCC 12 inlines differently
# and reports a false -Warray-bounds in tests/test_execute.cpp (std::string's move constructor),
# which the unit without it does not; turn it on only after a full -Werror build of every preset.
option(MRCR_PCH "Precompile Catch2 and CLI11 (with json and Eigen) for the tests and the CLI" OFF)
function(mrcr_pch target)
  if(MRCR_PCH)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()
set(MRCR_PCH_COMMON <nlohmann/json.hpp> <Eigen/Core> <algorithm> <functional> <map> <memory>
    <optional> <string> <vector>)

find_package(TBB REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(Threads REQUIRED)

function(mrcr_glob out)
  file(GLOB_RECURSE _files CONFIGURE_DEPENDS ${ARGN})
  set(${out} ${_files} PARENT_SCOPE)
endfunction()

# A layer: `mrcr_layer(mrcr_<layer> FOLDERS <folders> DEPS <lower layers and libraries>)`, one
# static library of the folders' sources (not their subfolders: each folder is named in the
# table) that links its dependencies PUBLIC, so that a layer sees what its lower layers may use.
# WHOLE_ARCHIVE: every binary that links the layer, directly or through another layer, gets
# each of its objects (see mrcr_planners). Folders in MRCR_LEFT_OUT (the TSan build) are not
# compiled; a layer left without sources is an interface library of its dependencies.
function(mrcr_layer name)
  cmake_parse_arguments(L "WHOLE_ARCHIVE" "" "FOLDERS;DEPS" ${ARGN})
  set(sources)
  foreach(folder ${L_FOLDERS})
    if(NOT folder IN_LIST MRCR_LEFT_OUT)
      file(GLOB folder_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${folder}/*.cpp)
      list(APPEND sources ${folder_sources})
    endif()
  endforeach()
  if(NOT sources)
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${name} INTERFACE ${L_DEPS})
  elseif(L_WHOLE_ARCHIVE)
    add_library(${name}_archive STATIC ${sources})
    target_include_directories(${name}_archive PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(${name}_archive PUBLIC ${L_DEPS})
    add_library(${name} INTERFACE)
    target_link_libraries(${name} INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,${name}_archive>")
  else()
    add_library(${name} STATIC ${sources})
    target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(${name} PUBLIC ${L_DEPS})
  endif()
endfunction()

mrcr_layer(mrcr_model FOLDERS engine/model engine/plan instances/io
           DEPS Eigen3::Eigen nlohmann_json::nlohmann_json Boost::boost)

# MRCR_FUZZ (the `fuzz` preset; clang only): the libFuzzer targets of tests/fuzz and the sources
# they read with, and nothing else. The normal builds never see them.
option(MRCR_FUZZ "Build only the libFuzzer targets of tests/fuzz (needs clang)" OFF)
if(MRCR_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()

include(CTest)
if(BUILD_TESTING)
  find_package(Catch2 2.13 REQUIRED)
  include(Catch)
  mrcr_glob(TEST_SRC tests/*.cpp)
  list(FILTER TEST_SRC EXCLUDE REGEX "/tests/fuzz/")  # libFuzzer targets: MRCR_FUZZ only
  set(MRCR_PCH_TESTS ${MRCR_PCH_COMMON} <catch2/catch.hpp>)
  # The runner defines CATCH_CONFIG_MAIN before including Catch2, so it cannot use the header
  # precompiled without it.
  # Catch2's implementation: alone (in parallel with the test units), and unoptimised (below),
  # since the runner's speed does not matter (-O3 costs 35 s of CPU here).
  set_source_files_properties(tests/main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON
                              SKIP_UNITY_BUILD_INCLUSION ON)
  # Extra flags for the test files alone (not the libraries they test): a test file only drives
  # the libraries, and its Catch2 assertions expand to much code that the optimizer works hard on.
  # The Release preset gives -O1 (a unit of eight test files: 31 CPU s at -O3, 21 at -O1), the
  # sanitizer presets -O0 (GCC 12 takes 4x longer to compile Catch2's expanded assertions under
  # ASan + UBSan at -O2 than at -O0, measured on tests/test_cli.cpp).
  set(MRCR_TEST_CXX_FLAGS "" CACHE STRING "Extra compile flags for the test files only (e.g. -O0)")
  separate_arguments(MRCR_TEST_CXX_FLAGS_LIST UNIX_COMMAND "${MRCR_TEST_CXX_FLAGS}")
  # The runner (Catch2's implementation, none of our code) at -O0 in every build, and under ASan
  # + UBSan not instrumented: 27 CPU s of the ASan build were this one unit, 12 s without both.
  if(MRCR_SANITIZE STREQUAL "address")
    set_source_files_properties(tests/main.cpp PROPERTIES COMPILE_OPTIONS "-O0;-fno-sanitize=address,undefined")
  else()
    set_source_files_properties(tests/main.cpp PROPERTIES COMPILE_OPTIONS -O0)
  endif()
  # The test files whose own code is the heavy part (brute-force references: closest approach,
  # dense sampling of separations, the independent reference motion) get these flags instead, each
  # file its own unit: -O3 in Release, -O1 in the sanitizer presets (at -O0 under ASan they ran 5 to
  # 25 times longer, 197 s for one test case).
  set(MRCR_TEST_REFERENCE_CXX_FLAGS "" CACHE STRING
      "Compile flags for the brute-force reference test files (after MRCR_TEST_CXX_FLAGS)")
  if(MRCR_TEST_REFERENCE_CXX_FLAGS)
    separate_arguments(reference_flags UNIX_COMMAND "${MRCR_TEST_REFERENCE_CXX_FLAGS}")
    set_source_files_properties(tests/test_separation.cpp tests/test_validator_separation.cpp
                                tests/test_reference_motion.cpp tests/test_obstacles.cpp
                                PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON COMPILE_OPTIONS "${reference_flags}")
  endif()
  # The layer table (README.md "Layout") against every include and the mrcr_layer lines below.
  add_test(NAME layers:includes COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/scripts/check-layers.py
           --root ${PROJECT_SOURCE_DIR})
endif()

# MRCR_SANITIZE=thread (the `tsan` preset) checks the parallel code (below): the executor and the
# renderers, which no test of parallel code reaches, are left out.
if(MRCR_SANITIZE STREQUAL "thread")
  set(MRCR_LEFT_OUT engine/execution instances/render)
endif()

mrcr_layer(mrcr_validate FOLDERS tools/validate DEPS mrcr_model Boost::boost)
mrcr_layer(mrcr_motion FOLDERS engine/geometry engine/motion DEPS mrcr_model Boost::boost TBB::tbb)
mrcr_layer(mrcr_timing FOLDERS engine/timing DEPS mrcr_motion nlohmann_json::nlohmann_json)
mrcr_layer(mrcr_heuristics FOLDERS heuristics DEPS mrcr_timing TBB::tbb)
mrcr_layer(mrcr_planner FOLDERS engine/planner
           DEPS mrcr_heuristics nlohmann_json::nlohmann_json TBB::tbb)
mrcr_layer(mrcr_parallel FOLDERS parallel DEPS mrcr_heuristics Threads::Threads)
# Each planner registers itself from its own file (engine/planner/Planner.hpp) and nothing refers
# to that file, so a plain static link would drop it: every binary that links the planners gets
# their library whole.
mrcr_layer(mrcr_planners WHOLE_ARCHIVE FOLDERS engine/planners
           DEPS mrcr_planner mrcr_parallel TBB::tbb)
mrcr_layer(mrcr_execution FOLDERS engine/execution
           DEPS mrcr_timing Boost::boost nlohmann_json::nlohmann_json)
mrcr_layer(mrcr_instances FOLDERS instances/generator instances/render instances/viewer
           DEPS mrcr_motion nlohmann_json::nlohmann_json)
# The plan viewer's page template (instances/viewer: real .html/.js/.css files) embedded into the
# binary as raw string literals by cmake/EmbedText.cmake: `mrcr view` writes a self-contained page.
if(NOT "instances/render" IN_LIST MRCR_LEFT_OUT)
  mrcr_glob(VIEWER_ASSETS instances/viewer/*.html instances/viewer/*.css instances/viewer/*.js)
  set(VIEWER_HEADER ${PROJECT_BINARY_DIR}/generated/instances/viewer/ViewerAssets.hpp)
  add_custom_command(OUTPUT ${VIEWER_HEADER}
    COMMAND ${CMAKE_COMMAND} -DOUT=${VIEWER_HEADER} -DNAMESPACE=mrcr::viewer_assets
            "-DFILES=${VIEWER_ASSETS}" -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
    DEPENDS ${VIEWER_ASSETS} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake VERBATIM)
  target_sources(mrcr_instances PRIVATE ${VIEWER_HEADER})
  target_include_directories(mrcr_instances PRIVATE ${PROJECT_BINARY_DIR}/generated)
endif()

if(MRCR_SANITIZE STREQUAL "thread")
  # TSan checks the parallel code: its binary holds only the test files with a test case tagged
  # [parallel] (and tests/support), and the TSan build stops here: no runner, CLI, benchmarks or
  # other tests. Any edit of a test file re-runs this selection.
  if(BUILD_TESTING)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${TEST_SRC})
    set(PARALLEL_TEST_SRC)
    foreach(src ${TEST_SRC})
      file(STRINGS ${src} parallel_cases REGEX "TEST_CASE\\(.*\\[parallel\\]")
      if(parallel_cases OR src MATCHES "/tests/(main\\.cpp|support/)")
        list(APPEND PARALLEL_TEST_SRC ${src})
      endif()
    endforeach()
    add_executable(mrcr_parallel_tests ${PARALLEL_TEST_SRC})
    target_link_libraries(mrcr_parallel_tests PRIVATE mrcr_planners mrcr_instances mrcr_validate
                          Catch2::Catch2)
    target_compile_definitions(mrcr_parallel_tests PRIVATE MRCR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_compile_options(mrcr_parallel_tests PRIVATE ${MRCR_TEST_CXX_FLAGS_LIST})
    mrcr_pch(mrcr_parallel_tests ${MRCR_PCH_TESTS})
    catch_discover_tests(mrcr_parallel_tests TEST_SPEC "[parallel]" TEST_PREFIX "parallel:"
                         PROPERTIES TIMEOUT 900 LABELS parallel)
  endif()
  return()
endif()

mrcr_layer(mrcr_runner FOLDERS experiments
           DEPS mrcr_planner mrcr_instances nlohmann_json::nlohmann_json Threads::Threads)
# A sweep's sidecar records the build type and asks git for the revision of this source tree.
target_compile_definitions(mrcr_runner PRIVATE MRCR_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
                           MRCR_GIT_DIR="${PROJECT_SOURCE_DIR}")

mrcr_glob(CLI_SRC tools/cli/*.cpp)
add_executable(mrcr ${CLI_SRC})
target_link_libraries(mrcr PRIVATE mrcr_runner mrcr_planners mrcr_execution mrcr_validate CLI11::CLI11)
# The command line's own files (and the bench programs' below) at -O1 in Release: they parse
# options, call the libraries (which keep -O3) and print; the optimizer's time on them was CLI11's
# and json's templates (a unit of eight subcommands: 24 CPU s at -O3, 12 at -O1).
set(MRCR_GLUE_RELEASE_FLAGS $<$<CONFIG:Release>:-O1>)
target_compile_options(mrcr PRIVATE ${MRCR_GLUE_RELEASE_FLAGS})
mrcr_pch(mrcr ${MRCR_PCH_COMMON} <CLI/CLI.hpp>)

# Benchmarks print figures; they are never part of the test suite. All bench programs are one
# executable (tools/bench/BenchMain.hpp says why), with a link per program beside it, so that
# `build/release/bench_large` runs bench_large.
mrcr_glob(BENCH_SRC tools/bench/*.cpp)
add_executable(mrcr_bench ${BENCH_SRC})
target_link_libraries(mrcr_bench PRIVATE mrcr_runner mrcr_planners mrcr_execution mrcr_validate CLI11::CLI11)
target_compile_definitions(mrcr_bench PRIVATE MRCR_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(mrcr_bench PRIVATE ${MRCR_GLUE_RELEASE_FLAGS})
foreach(src ${BENCH_SRC})
  get_filename_component(name ${src} NAME_WE)
  if(name MATCHES "^bench_")
    add_custom_command(TARGET mrcr_bench POST_BUILD
                       COMMAND ${CMAKE_COMMAND} -E create_symlink mrcr_bench ${name}
                       WORKING_DIRECTORY $<TARGET_FILE_DIR:mrcr_bench> VERBATIM)
  endif()
endforeach()

if(BUILD_TESTING)
  add_executable(mrcr_tests ${TEST_SRC})
  target_link_libraries(mrcr_tests PRIVATE mrcr_runner mrcr_planners mrcr_execution mrcr_validate
                        Catch2::Catch2)
  target_compile_definitions(mrcr_tests PRIVATE
    MRCR_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MRCR_CLI="$<TARGET_FILE:mrcr>")
  target_compile_options(mrcr_tests PRIVATE ${MRCR_TEST_CXX_FLAGS_LIST})
  mrcr_pch(mrcr_tests ${MRCR_PCH_TESTS})
  add_dependencies(mrcr_tests mrcr)
  # Every test once: the tests of parallel code (Catch2 tag [parallel]) carry the label
  # `parallel` (the TSan build above runs just them).
  catch_discover_tests(mrcr_tests TEST_SPEC "~[parallel]" TEST_PREFIX "mrcr:" PROPERTIES TIMEOUT 600)
  catch_discover_tests(mrcr_tests TEST_SPEC "[parallel]" TEST_PREFIX "parallel:"
                       PROPERTIES TIMEOUT 900 LABELS parallel)
  # The plan viewer in a real browser (headless chromium): pixels probed where the plan says the
  # robots are. Exit 77 = skipped (chromium missing outside CI); in CI a missing chromium fails.
  # Not in the sanitizer builds: what it checks is the page's script, the same bytes in every
  # build (the view tests of mrcr_tests run `mrcr view` under the sanitizers), and its 40 s of
  # chromium would run again for nothing.
  if(NOT MRCR_SANITIZE)
    add_test(NAME browser:view COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/browser/test_view.py
             --mrcr $<TARGET_FILE:mrcr> --work ${PROJECT_BINARY_DIR}/browser-test)
    # COST: ctest -j starts the costliest tests first; chromium's 40 s of mostly waiting then runs
    # beside the other tests instead of alone after them (a clean clone has no cost data).
    set_tests_properties(browser:view PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77 COST 1000)
  endif()
endif()
