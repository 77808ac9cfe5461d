cmake_minimum_required(VERSION 3.25)
# VTK needs the C language enabled (its MPI module probes MPI_C).
project(polystream VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(POLYSTREAM_GUI "Build the Qt/VTK widgets and polystream-gui" ON)
option(POLYSTREAM_TESTS "Build the tests" ON)
option(POLYSTREAM_BENCH "Build the benchmarks" ON)
option(POLYSTREAM_WERROR "Treat warnings as errors" OFF)
option(POLYSTREAM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(POLYSTREAM_FUZZ "Build libFuzzer targets (needs clang)" OFF)

# GCC 12.2 (Debian 12's compiler) at -O3 miscompiles double -> float -> double roundings that
# its SLP vectorizer pairs: in `for (double& x : p) x = static_cast<float>(x);` over a
# std::array<double, 3>, two of the three coordinates come out unrounded (seen December 2026;
# -O2 and -O3 -fno-tree-slp-vectorize are right). Polystream rounds to float on purpose (lossless
# float32 positions, the Draco quantization convention, the streaming coder's float mode), so
# that vectorizer stays off for GCC; GeometryCoding.ForcedFloat32RoundsDoubleInput fails without.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-fno-tree-slp-vectorize)
endif()

# Warnings for our own targets only (never for third-party headers).
set(POLYSTREAM_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(POLYSTREAM_WERROR)
  list(APPEND POLYSTREAM_WARNINGS -Werror)
endif()
function(polystream_target_defaults target)
  target_compile_options(${target} PRIVATE ${POLYSTREAM_WARNINGS})
endfunction()

if(POLYSTREAM_FUZZ)
  # Coverage feedback needs the library instrumented too, not only the fuzz entry points.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # The containers' CRC-32s would stop almost every mutation before the decoders: a fuzzing
  # build accepts any CRC (ps::crc_matches) so the fuzzer reaches what lies behind them. The
  # tests check the CRCs, so they cannot share such a build.
  if(POLYSTREAM_TESTS)
    message(FATAL_ERROR "POLYSTREAM_FUZZ accepts damaged CRCs; configure it with POLYSTREAM_TESTS=OFF (preset fuzz)")
  endif()
  add_compile_definitions(POLYSTREAM_FUZZING_ACCEPTS_ANY_CRC)
endif()
if(POLYSTREAM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # GCC 12's -Wmaybe-uninitialized is unreliable under the sanitizers' instrumentation (its
  # manual says so) and fires inside OpenMesh's PropertyT<Vec3d>::push_back; the Release
  # build keeps the warning on.
  list(APPEND POLYSTREAM_WARNINGS -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

# Order matters: VTK (which loads TBBConfig) must be found before OpenVDB's FindTBB.
if(POLYSTREAM_GUI)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets OpenGL Test Concurrent)
  find_package(VTK 9.1 REQUIRED COMPONENTS GUISupportQt RenderingOpenGL2 RenderingCore
    InteractionStyle RenderingFreeType RenderingAnnotation CommonCore CommonDataModel CommonColor
    FiltersSources FiltersCore IOImage InteractionWidgets)
else()
  find_package(TBB CONFIG REQUIRED)
endif()
find_package(OpenMesh REQUIRED)
list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB)
find_package(OpenVDB REQUIRED COMPONENTS openvdb)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Spectra REQUIRED)
find_package(meshoptimizer REQUIRED)
find_package(nanoflann REQUIRED)
find_package(Threads REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)

add_subdirectory(core)
if(POLYSTREAM_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)

if(POLYSTREAM_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(POLYSTREAM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(POLYSTREAM_BENCH)
  find_package(benchmark 1.7 REQUIRED)
  find_package(draco REQUIRED)
  add_subdirectory(tests/bench)
endif()
