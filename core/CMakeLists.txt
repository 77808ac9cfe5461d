# The core library: plain C++20, no Qt, no VTK.
# One folder per capability; every .cpp directly inside a capability folder belongs to the library.
file(GLOB POLYSTREAM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
add_library(polystream_core STATIC ${POLYSTREAM_CORE_SOURCES})
add_library(polystream::core ALIAS polystream_core)
target_include_directories(polystream_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(polystream_core
  PUBLIC OpenMeshCore Threads::Threads
  PRIVATE OpenVDB::openvdb Eigen3::Eigen Spectra::Spectra meshoptimizer::meshoptimizer
  # nanoflann: the k-d tree of the geometry encoder's nearest-position search (core/geometry).
  nanoflann::nanoflann
  # PNG: core/stream writes layout diagrams through libpng; zlib: CRC-32 (core/common/crc32.h).
  PNG::PNG ZLIB::ZLIB)
polystream_target_defaults(polystream_core)
