# One GoogleTest executable per kernel family; every TEST becomes a CTest test.
function (sparsevr_add_unit_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE SparseVR::Kernels GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name}
    DISCOVERY_TIMEOUT 120
    TEST_PREFIX "${name}."
    PROPERTIES LABELS "unit" TIMEOUT 300)
endfunction ()

sparsevr_add_unit_test(SyntheticScenesTest SyntheticScenesTest.cxx)
sparsevr_add_unit_test(SeedSamplingTest SeedSamplingTest.cxx)
sparsevr_add_unit_test(PaintStrokesTest PaintStrokesTest.cxx)
sparsevr_add_unit_test(ClassificationAccuracyTest ClassificationAccuracyTest.cxx)
sparsevr_add_unit_test(CSCSolverTest CSCSolverTest.cxx)
sparsevr_add_unit_test(CSCLearningTest CSCLearningTest.cxx)
sparsevr_add_unit_test(CSCHierarchyTest CSCHierarchyTest.cxx)
sparsevr_add_unit_test(CSCPyramidTest CSCPyramidTest.cxx)
sparsevr_add_unit_test(CSCCodingPlanTest CSCCodingPlanTest.cxx)
sparsevr_add_unit_test(CSCFriendlyGridTest CSCFriendlyGridTest.cxx)
sparsevr_add_unit_test(CSCDefaultsTest CSCDefaultsTest.cxx)
target_compile_definitions(CSCDefaultsTest PRIVATE SPARSEVR_CSC_XML="${PROJECT_SOURCE_DIR}/XML/HierarchicalCSCFeatures.xml")
sparsevr_add_unit_test(CSCModelChoiceTest CSCModelChoiceTest.cxx)
sparsevr_add_unit_test(ProbabilisticCompositorTest ProbabilisticCompositorTest.cxx)
target_link_libraries(ProbabilisticCompositorTest PRIVATE SparseVR::RenderKernels)
sparsevr_add_unit_test(ForestTest ForestTest.cxx)
sparsevr_add_unit_test(IntensityFeaturesTest IntensityFeaturesTest.cxx)
sparsevr_add_unit_test(ReliabilityTest ReliabilityTest.cxx)
sparsevr_add_unit_test(ClassNamesTest ClassNamesTest.cxx)
sparsevr_add_unit_test(FilterBankTest FilterBankTest.cxx)

sparsevr_add_unit_test(CSCBlockwiseTest CSCBlockwiseTest.cxx)

sparsevr_add_unit_test(CSCSlabTest CSCSlabTest.cxx)
