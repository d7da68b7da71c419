target_sources(SparseVRKernels PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/GridGeometry.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/LabelCounts.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/PaintStrokes.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/SeedSampling.cxx)
