cmake_minimum_required(VERSION 3.20)
project(forcebench VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FB_WERROR "Treat warnings in forcebench's own code as errors" ON)
option(FB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FB_BUILD_TESTS "Build the tests" ON)
option(FB_FUZZ "Build the libFuzzer target scenario_fuzz (clang only; scripts/fuzz.sh)" OFF)
# Each target's sources compiled in batches of 8 (one translation unit each): the heavy headers
# (MuJoCo, Eigen, nlohmann-json, CLI11) are parsed once a batch instead of once a file, which
# makes a clean build much quicker. OFF compiles file by file (quicker incremental rebuilds, and
# it shows a file that lacks an include another file of its batch brought in).
option(FB_UNITY_BUILD "Compile each target's sources in batches (CMake unity build)" ON)
set(CMAKE_UNITY_BUILD ${FB_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)

find_package(mujoco 2.2.2 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(NLopt 2.7 REQUIRED)  # forcebench tune (Debian libnlopt-cxx-dev)
include(GNUInstallDirs)

# Off-screen rendering is optional: without OSMesa forcebench builds and runs, and --frames
# explains why it cannot render.
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h)
find_library(OSMESA_LIBRARY OSMesa)
find_path(LODEPNG_INCLUDE_DIR lodepng.h)
find_library(LODEPNG_LIBRARY lodepng)
option(FB_RENDER "off-screen rendering when OSMesa and lodepng are found (OFF: a build without)" ON)
if(FB_RENDER AND OSMESA_INCLUDE_DIR AND OSMESA_LIBRARY AND LODEPNG_INCLUDE_DIR AND LODEPNG_LIBRARY)
  set(FB_HAVE_RENDER ON)
else()
  set(FB_HAVE_RENDER OFF)
endif()
message(STATUS "forcebench: off-screen rendering (OSMesa + lodepng): ${FB_HAVE_RENDER}")

# Version and build context, recorded in every metrics.json. The git revision is taken at
# every build (scripts/git_revision.cmake), not at configure time.
configure_file(src/core/build_info.h.in ${CMAKE_BINARY_DIR}/generated/core/build_info.h @ONLY)
set(FB_REVISION_CC ${CMAKE_BINARY_DIR}/generated/core/git_revision.cc)
add_custom_target(fb_git_revision
                  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${FB_REVISION_CC}
                          -P ${CMAKE_SOURCE_DIR}/scripts/git_revision.cmake
                  BYPRODUCTS ${FB_REVISION_CC}
                  COMMENT "git revision")

set(FB_WARNINGS -Wall -Wextra -Wpedantic)
if(FB_WERROR)
  list(APPEND FB_WARNINGS -Werror)
endif()
if(FB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FB_FUZZ needs clang (CXX=clang++-14), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  # Coverage for libFuzzer and both sanitizers on every library the target links.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# One static library per folder of src/; dependencies point one way (docs/design/index.md).
# RECURSE takes the sources of the subfolders too (plant/: one subfolder per plant, per workpiece
# and the common MuJoCo plumbing).
function(fb_module name)
  cmake_parse_arguments(ARG "RECURSE" "" "DEPS" ${ARGN})
  if(ARG_RECURSE)
    file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${name}/*.cc)
  else()
    file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${name}/*.cc)
  endif()
  add_library(fb_${name} STATIC ${srcs})
  target_include_directories(
    fb_${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/src>
                      $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>
                      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/forcebench>)
  target_compile_options(fb_${name} PRIVATE ${FB_WARNINGS})
  target_link_libraries(fb_${name} PUBLIC ${ARG_DEPS})
endfunction()

fb_module(core DEPS ${CMAKE_DL_LIBS})
target_sources(fb_core PRIVATE ${FB_REVISION_CC})
add_dependencies(fb_core fb_git_revision)
# The data paths' resolver (core/data_paths.h): where data lies in an installation (relative to
# its prefix) and in this build tree.
target_compile_definitions(
  fb_core PRIVATE FB_SOURCE_DIR="${CMAKE_SOURCE_DIR}" FB_BUILD_DIR="${CMAKE_BINARY_DIR}"
                  FB_INSTALL_BINDIR="${CMAKE_INSTALL_BINDIR}"
                  FB_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}"
                  FB_INSTALL_DATADIR="${CMAKE_INSTALL_DATADIR}")
fb_module(control DEPS fb_core Eigen3::Eigen ${CMAKE_DL_LIBS})
# A controller plugin (control/plugin.h) links these two into its shared library: they are
# built position-independent for that.
set_target_properties(fb_core fb_control PROPERTIES POSITION_INDEPENDENT_CODE ON)
fb_module(sensing DEPS fb_core)
fb_module(metrics DEPS fb_core)
fb_module(scenario DEPS fb_core nlohmann_json::nlohmann_json)
fb_module(plant RECURSE DEPS fb_core fb_scenario mujoco::mujoco Eigen3::Eigen)
# Validation tooling, not part of the library: the tape's beam-theory probes (tests and
# scripts/tape_convergence.sh link it; it is not installed).
fb_module(validation DEPS fb_core fb_plant)
# record renders through the MuJoCo error guard of plant/mujoco/mujoco_guard.h.
fb_module(record DEPS fb_core fb_metrics fb_plant nlohmann_json::nlohmann_json Threads::Threads)
fb_module(gate DEPS fb_core nlohmann_json::nlohmann_json)
fb_module(runner DEPS fb_core fb_control fb_sensing fb_scenario fb_plant fb_metrics fb_record)
fb_module(sweep DEPS fb_core fb_scenario fb_runner)
fb_module(tune DEPS fb_core fb_scenario fb_runner fb_sweep NLopt::nlopt Threads::Threads)

# Rendering is a module opened only when a run renders (record/render_module.h): OSMesa and its
# libLLVM cost tens of megabytes of resident memory once mapped, so nothing else links them. The
# module is built beside the forcebench executable and installed into the library folder; it
# holds the pure helpers it needs and calls the program's MuJoCo error guard through its Host
# table.
target_link_libraries(fb_record PUBLIC mujoco::mujoco ${CMAKE_DL_LIBS})
if(FB_HAVE_RENDER)
  file(GLOB render_srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/record/render/*.cc)
  add_library(fb_render MODULE ${render_srcs}
              ${CMAKE_SOURCE_DIR}/src/record/frame_settings.cc
              ${CMAKE_SOURCE_DIR}/src/record/state_snapshot.cc
              ${CMAKE_SOURCE_DIR}/src/metrics/key_moments.cc ${CMAKE_SOURCE_DIR}/src/core/text.cc
              ${CMAKE_SOURCE_DIR}/src/core/spawn.cc ${CMAKE_SOURCE_DIR}/src/core/file_text.cc)
  set_target_properties(fb_render PROPERTIES OUTPUT_NAME forcebench_render
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
                        CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_include_directories(fb_render PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated
                                               ${OSMESA_INCLUDE_DIR} ${LODEPNG_INCLUDE_DIR})
  target_link_libraries(fb_render PRIVATE mujoco::mujoco ${OSMESA_LIBRARY} ${LODEPNG_LIBRARY}
                                          Threads::Threads)
  target_compile_options(fb_render PRIVATE ${FB_WARNINGS})
  if(NOT FB_SANITIZE AND NOT FB_FUZZ)
    target_link_options(fb_render PRIVATE -Wl,--no-undefined)  # every symbol resolved at build
  endif()
  add_dependencies(fb_record fb_render)
  target_compile_definitions(fb_record PUBLIC FB_HAVE_RENDER=1)
  install(TARGETS fb_render LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
else()
  target_compile_definitions(fb_record PUBLIC FB_HAVE_RENDER=0)
endif()

# The library as one target: forcebench::forcebench (in the build tree, fb_library).
add_library(fb_library INTERFACE)
target_link_libraries(fb_library INTERFACE fb_runner fb_gate fb_sweep fb_tune)
set_target_properties(fb_library PROPERTIES EXPORT_NAME forcebench)
if(FB_SANITIZE)
  # A program built against a sanitized package links the sanitizer runtimes too.
  target_link_options(fb_library INTERFACE -fsanitize=address,undefined)
endif()
add_library(forcebench::forcebench ALIAS fb_library)

# What a controller plugin links: forcebench::plugin (docs/tutorials/controller.md). The
# static control and core libraries go into the plugin, their symbols hidden, so the plugin
# depends on no symbol of the forcebench binary that loads it.
add_library(fb_plugin INTERFACE)
target_link_libraries(fb_plugin INTERFACE fb_control)
target_link_options(fb_plugin INTERFACE "LINKER:--exclude-libs,ALL")
set_target_properties(fb_plugin PROPERTIES EXPORT_NAME plugin)
if(FB_SANITIZE)
  target_link_options(fb_plugin INTERFACE -fsanitize=address,undefined)
endif()

file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.cc)
add_executable(forcebench ${cli_srcs})
target_link_libraries(forcebench PRIVATE fb_library CLI11::CLI11)
target_compile_options(forcebench PRIVATE ${FB_WARNINGS})

# cmake --install: the CLI, the static libraries with their headers, the data (models, presets,
# the shipped suites, the plotting scripts) and a CMake package (find_package(forcebench) ->
# forcebench::forcebench). Everything is found relative to the installed files
# (core/data_paths.h), so the prefix may be moved.
install(TARGETS forcebench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS fb_core fb_control fb_sensing fb_metrics fb_scenario fb_plant fb_record fb_runner
                fb_gate fb_sweep fb_tune fb_library fb_plugin
        EXPORT forcebenchTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY src/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/forcebench
        FILES_MATCHING PATTERN "*.h" PATTERN "cli" EXCLUDE PATTERN "validation" EXCLUDE)
install(FILES ${CMAKE_BINARY_DIR}/generated/core/build_info.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/forcebench/core)
set(FB_DATA_DESTINATION ${CMAKE_INSTALL_DATADIR}/forcebench)
install(DIRECTORY models/ DESTINATION ${FB_DATA_DESTINATION}/models)
install(DIRECTORY scenarios/presets/ DESTINATION ${FB_DATA_DESTINATION}/presets)
install(DIRECTORY scenarios/ DESTINATION ${FB_DATA_DESTINATION}/scenarios
        PATTERN presets EXCLUDE)
install(PROGRAMS scripts/plot_runs.py scripts/plot_sweep.py
        DESTINATION ${FB_DATA_DESTINATION}/scripts)

# The package, twice: installed (lib/cmake/forcebench/, the targets of the install tree) and in
# this build folder (CMAKE_PREFIX_PATH=build: the build tree's targets and headers, its data in
# the source tree), from one template.
include(CMakePackageConfigHelpers)
set(FB_PACKAGE_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/forcebench)
install(EXPORT forcebenchTargets NAMESPACE forcebench:: DESTINATION ${FB_PACKAGE_DESTINATION})
export(EXPORT forcebenchTargets NAMESPACE forcebench::
       FILE ${CMAKE_BINARY_DIR}/forcebenchTargets.cmake)
configure_package_config_file(scripts/forcebenchConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/package-install/forcebenchConfig.cmake
                              INSTALL_DESTINATION ${FB_PACKAGE_DESTINATION})
configure_package_config_file(scripts/forcebenchConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/forcebenchConfig.cmake
                              INSTALL_DESTINATION . INSTALL_PREFIX ${CMAKE_BINARY_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/forcebenchConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
configure_file(scripts/forcebench_package.cc.in ${CMAKE_BINARY_DIR}/forcebench_package.cc.in
               COPYONLY)
install(FILES ${CMAKE_BINARY_DIR}/package-install/forcebenchConfig.cmake
              ${CMAKE_BINARY_DIR}/forcebenchConfigVersion.cmake
              scripts/forcebench_package.cc.in
        DESTINATION ${FB_PACKAGE_DESTINATION})

if(FB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# Benchmarks (Google Benchmark), built when the library is installed: build/bench/render_bench.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_subdirectory(bench)
endif()
