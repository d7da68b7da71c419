# SparseVR's numerical kernels: plain C++17 on raw arrays and extents, no VTK. The VTK module in
# Filters/ is a thin adapter over them; Testing/Cxx unit-tests and Testing/Benchmarks times them.
# Each family adds its sources from its own folder.
add_library(SparseVRKernels STATIC)
add_library(SparseVR::Kernels ALIAS SparseVRKernels)
target_include_directories(SparseVRKernels PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_features(SparseVRKernels PUBLIC cxx_std_17)
target_link_libraries(SparseVRKernels PUBLIC OpenMP::OpenMP_CXX PkgConfig::FFTW3F)
# zlib: the forest model file's CRC-32 (the same libz.so.1 Debian's VTK links)
find_package(ZLIB REQUIRED)
target_link_libraries(SparseVRKernels PRIVATE ZLIB::ZLIB)
set_target_properties(SparseVRKernels PROPERTIES POSITION_INDEPENDENT_CODE ON)
# -O3 with vectorised loops matters for the per-frequency solves and the forest traversal.
target_compile_options(SparseVRKernels PRIVATE $<$<CONFIG:Release>:-O3>)

target_sources(SparseVRKernels PRIVATE
  common/CodeBuffer.cxx
  common/Communicator.cxx
  common/FloatSort.cxx
  common/HaloExchange.cxx
  common/HugePages.cxx
  common/MappedBuffer.cxx
  common/Memory.cxx
  common/PieceLayout.cxx)

add_subdirectory(scenes)
add_subdirectory(seeds)
add_subdirectory(accuracy)
add_subdirectory(csc)
add_subdirectory(forest)
add_subdirectory(features)
