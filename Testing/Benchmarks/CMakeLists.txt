# Benchmarks print figures against floors measured in the same run; they are built with the
# project and run by hand (see the README), never as timed tests.

# Forest: SparseVR vs scikit-learn on the same exported data (README: "Forest benchmark").
add_executable(ForestBenchmark ForestBenchmark.cxx)
target_link_libraries(ForestBenchmark PRIVATE SparseVR::Kernels)
target_compile_options(ForestBenchmark PRIVATE $<$<CONFIG:Release>:-O3>)
target_compile_definitions(ForestBenchmark PRIVATE
  SPARSEVR_SKLEARN_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/ForestBenchmarkSklearn.py")

# Forest quantiser: fit and encode of a default pipeline's features, and its sample sort against
# std::sort (README: "Forest benchmark").
add_executable(QuantiserBenchmark QuantiserBenchmark.cxx)
target_link_libraries(QuantiserBenchmark PRIVATE SparseVR::Kernels)
target_compile_options(QuantiserBenchmark PRIVATE $<$<CONFIG:Release>:-O3>)

# Probabilistic Volume: recomposition after a transfer-function edit (README: "Probabilistic
# Volume benchmark"); the frame-time comparison with the Volume representation is the pvbatch
# script ProbabilisticVolumeFrameTime.py next to it.
add_executable(ProbabilisticCompositorBenchmark ProbabilisticCompositorBenchmark.cxx)
target_link_libraries(ProbabilisticCompositorBenchmark PRIVATE SparseVR::RenderKernels)
target_compile_options(ProbabilisticCompositorBenchmark PRIVATE $<$<CONFIG:Release>:-O3>)

# Hierarchical CSC: coding iteration against the FFT floor, full default features (time, peak
# RSS), boundary study (README: "CSC benchmark"); Testing/Benchmarks/csc_benchmark.sh runs every
# size in its own process.
add_executable(CSCBenchmark CSCBenchmark.cxx)
target_link_libraries(CSCBenchmark PRIVATE SparseVR::Kernels)
# the CSC tests' scenes and feature comparison (CSCTestData.h)
target_include_directories(CSCBenchmark PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../Cxx)
target_compile_options(CSCBenchmark PRIVATE $<$<CONFIG:Release>:-O3>)

# Filter Bank Features: the kernel against scipy.ndimage (and VIGRA when importable) on the same
# volume and features in one run, with the largest difference per family (README: "Filter bank").
add_executable(FilterBankBenchmark FilterBankBenchmark.cxx)
target_link_libraries(FilterBankBenchmark PRIVATE SparseVR::Kernels)
target_compile_options(FilterBankBenchmark PRIVATE $<$<CONFIG:Release>:-O3>)
target_compile_definitions(FilterBankBenchmark PRIVATE
  SPARSEVR_SCIPY_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/FilterBankBenchmarkScipy.py")
