target_sources(SparseVRKernels PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/IntensityFeatures.cxx)
