target_sources(SparseVRKernels PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/DistributedForest.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/FeatureQuantiser.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/ForestModel.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/ForestTrainer.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/ForestSerialisation.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/SliceValidation.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/StridedCodes.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/TrainingSample.cxx)
