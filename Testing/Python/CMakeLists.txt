# pvbatch tests: each script loads the built plugin (SPARSEVR_PLUGIN), asserts real values and,
# where it renders, compares with a baseline PNG in Testing/Data/Baseline (-B) writing the
# rendered image to the temporary folder (-T) when it differs or no baseline exists.
set(sparsevr_baseline_dir "${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline")
set(sparsevr_test_temp_dir "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${sparsevr_test_temp_dir}")

function (sparsevr_add_pvbatch_test name script)
  cmake_parse_arguments(arg "" "TIMEOUT" "" ${ARGN})
  if (NOT arg_TIMEOUT)
    set(arg_TIMEOUT 300)
  endif ()
  add_test(
    NAME "pvbatch.${name}"
    COMMAND ParaView::pvbatch --dr "${CMAKE_CURRENT_SOURCE_DIR}/${script}"
            -B "${sparsevr_baseline_dir}" -T "${sparsevr_test_temp_dir}")
  set_tests_properties("pvbatch.${name}" PROPERTIES
    LABELS "pvbatch"
    TIMEOUT ${arg_TIMEOUT}
    # A VTK/ParaView error line means the test is wrong even if its assertions held.
    FAIL_REGULAR_EXPRESSION "ERR\\|;Traceback"
    ENVIRONMENT "SPARSEVR_PLUGIN=$<TARGET_FILE:SparseVR>;SPARSEVR_SHARED_DATA=${SPARSEVR_SHARED_DATA_DIR};PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR};OMP_NUM_THREADS=2")
endfunction ()

sparsevr_add_pvbatch_test(PluginLoads TestPluginLoads.py)
sparsevr_add_pvbatch_test(SyntheticScene TestSyntheticScene.py)
sparsevr_add_pvbatch_test(SeedDatasets TestSeedDatasets.py)
sparsevr_add_pvbatch_test(ClassificationAccuracy TestClassificationAccuracy.py)
sparsevr_add_pvbatch_test(BadInput TestBadInput.py)
sparsevr_add_pvbatch_test(SceneRendering TestSceneRendering.py)
