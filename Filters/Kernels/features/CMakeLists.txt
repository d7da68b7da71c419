set(sparsevr_filter_bank_sources
  ${CMAKE_CURRENT_SOURCE_DIR}/FilterBank.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/GaussianKernel.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/GaussianSmoothing.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/SeparableConvolution.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/SymmetricEigenvalues.cxx)
target_sources(SparseVRKernels PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/IntensityFeatures.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/ValueRange.cxx
  ${sparsevr_filter_bank_sources})
# The filter bank's loops vectorise only without errno from sqrt (-fno-math-errno; no caller reads
# errno), and multiply-adds are fused where the processor has FMA (the x86-64-v3/v4 clones):
# every voxel still runs the same instruction sequence, so results stay bitwise independent of
# the thread count and of the piece a voxel is computed in (the unit tests check both).
set_source_files_properties(${sparsevr_filter_bank_sources}
  DIRECTORY "${PROJECT_SOURCE_DIR}/Filters/Kernels"
  PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-ffp-contract=fast")
