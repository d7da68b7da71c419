# The compositor kernel of the Probabilistic Volume representation: plain C++17 on raw arrays (N
# class-probability arrays + one sampled transfer-function table per class -> 8-bit RGBA), no
# VTK. The representation module in Representations/ adapts it; Testing/Cxx unit-tests it and
# Testing/Benchmarks times it. It uses the shared helpers of Filters/Kernels/common (errors,
# deterministic parallel loops), hence the link to SparseVR::Kernels.
add_library(SparseVRRenderKernels STATIC)
add_library(SparseVR::RenderKernels ALIAS SparseVRRenderKernels)
target_include_directories(SparseVRRenderKernels PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_features(SparseVRRenderKernels PUBLIC cxx_std_17)
target_link_libraries(SparseVRRenderKernels PUBLIC SparseVR::Kernels OpenMP::OpenMP_CXX)
set_target_properties(SparseVRRenderKernels PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Recomposition after a transfer-function edit runs over every voxel and class: -O3 lets the
# per-class RGBA update vectorise.
target_compile_options(SparseVRRenderKernels PRIVATE $<$<CONFIG:Release>:-O3>)

target_sources(SparseVRRenderKernels PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/compositor/ProbabilisticCompositor.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/compositor/ClassDefaults.cxx)
