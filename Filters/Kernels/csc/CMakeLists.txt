target_sources(SparseVRKernels PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/ADMM.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/ADMMSolve.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/BlockwiseCoding.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/CodingPlan.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/Dictionary.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/DictionaryLearning.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/DictionaryUpdate.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/FamilyChoice.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/FFT.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/HierarchicalCSC.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/LearningMosaic.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/LevelMessages.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/ModelChoice.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/Pyramid.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/SlabCoding.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/SlabFFT.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/SparseCoding.cxx)
