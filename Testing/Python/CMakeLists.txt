# pvbatch tests: each script loads the built plugin (SPARSEVR_PLUGIN), asserts real values and,
# where it renders, compares with a baseline PNG in Testing/Data/Baseline (-B) writing the
# rendered image to the temporary folder (-T) when it differs or no baseline exists.
set(sparsevr_baseline_dir "${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline")
set(sparsevr_test_temp_dir "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${sparsevr_test_temp_dir}")

set(sparsevr_test_environment
  "SPARSEVR_PLUGIN=$<TARGET_FILE:SparseVR>"
  "SPARSEVR_SHARED_DATA=${SPARSEVR_SHARED_DATA_DIR}"
  "SPARSEVR_PVSERVER=$<TARGET_FILE:ParaView::pvserver>"
  "SPARSEVR_PVBATCH=$<TARGET_FILE:ParaView::pvbatch>"
  "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}"
  "SPARSEVR_MPIEXEC=${MPIEXEC_EXECUTABLE}"
  "SPARSEVR_MPI_REFERENCE=${sparsevr_test_temp_dir}/mpi-reference.npz"
  "SPARSEVR_TEST_ABORT_CLICKER=$<TARGET_FILE:SparseVRTestAbortClicker>"
  "OMP_NUM_THREADS=2")

# sparsevr_add_python_test(<name> <script> [CLIENT pvbatch|pvpython|paraview] [TIMEOUT s])
function (sparsevr_add_python_test name script)
  cmake_parse_arguments(arg "" "TIMEOUT;CLIENT" "" ${ARGN})
  if (NOT arg_TIMEOUT)
    set(arg_TIMEOUT 300)
  endif ()
  if (NOT arg_CLIENT)
    set(arg_CLIENT pvbatch)
  endif ()
  set(script_path "${CMAKE_CURRENT_SOURCE_DIR}/${script}")
  if (arg_CLIENT STREQUAL "paraview")
    set(command ParaView::paraview "--script=${script_path}" --exit)
  else ()
    set(command ParaView::${arg_CLIENT} --dr "${script_path}"
      -B "${sparsevr_baseline_dir}" -T "${sparsevr_test_temp_dir}")
  endif ()
  add_test(NAME "${arg_CLIENT}.${name}" COMMAND ${command})
  set_tests_properties("${arg_CLIENT}.${name}" PROPERTIES
    LABELS "${arg_CLIENT}"
    TIMEOUT ${arg_TIMEOUT}
    # A VTK/ParaView error line means the test is wrong even if its assertions held.
    FAIL_REGULAR_EXPRESSION "ERR\\|;Traceback"
    ENVIRONMENT "${sparsevr_test_environment}")
  if (arg_CLIENT STREQUAL "paraview")
    # GUI windows share the test run's X display: one at a time (see sparsevr_add_gui_events_test)
    set_tests_properties("${arg_CLIENT}.${name}" PROPERTIES RESOURCE_LOCK x_display_windows)
  endif ()
endfunction ()

# sparsevr_add_mpi_test(<name> <script> RANKS <n> [SYMMETRIC] [CLIENT pvpython]): under mpiexec
# (oversubscribed on this 2-core machine, one thread per rank), named mpi<n>.<name>; pvpython
# tests start their own multi-rank pvserver instead. Every MPI test compares with the one-rank
# results the mpi.Reference test writes.
function (sparsevr_add_mpi_test name script)
  cmake_parse_arguments(arg "SYMMETRIC" "RANKS;CLIENT" "" ${ARGN})
  set(script_path "${CMAKE_CURRENT_SOURCE_DIR}/${script}")
  set(arguments --dr "${script_path}" -B "${sparsevr_baseline_dir}" -T "${sparsevr_test_temp_dir}")
  if (arg_CLIENT STREQUAL "pvpython")
    set(command ParaView::pvpython ${arguments})
  else ()
    set(symmetric)
    if (arg_SYMMETRIC)
      set(symmetric --symmetric)
    endif ()
    set(command "${MPIEXEC_EXECUTABLE}" --allow-run-as-root --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${arg_RANKS}
      $<TARGET_FILE:ParaView::pvbatch> ${symmetric} ${arguments})
  endif ()
  set(test "mpi${arg_RANKS}.${name}")
  add_test(NAME "${test}" COMMAND ${command})
  set(environment ${sparsevr_test_environment})
  list(FILTER environment EXCLUDE REGEX "^OMP_NUM_THREADS=")
  set_tests_properties("${test}" PROPERTIES
    LABELS "mpi"
    TIMEOUT 300
    FAIL_REGULAR_EXPRESSION "ERR\\|;Traceback"
    FIXTURES_REQUIRED mpi_reference
    ENVIRONMENT "${environment};OMP_NUM_THREADS=1")
endfunction ()

# sparsevr_add_gui_events_test(<name> <events.xml> [MAX_ACTIONS n] [EXPECT text...] [TIMEOUT s]): the real paraview
# replays a recorded session (Testing/GUI/<events.xml>); run_gui_test.py counts its user actions.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
function (sparsevr_add_gui_events_test name events)
  cmake_parse_arguments(arg "" "TIMEOUT;MAX_ACTIONS" "EXPECT" ${ARGN})
  if (NOT arg_TIMEOUT)
    set(arg_TIMEOUT 600)
  endif ()
  set(limit)
  if (arg_MAX_ACTIONS)
    set(limit --max-actions ${arg_MAX_ACTIONS})
  endif ()
  foreach (marker IN LISTS arg_EXPECT)
    list(APPEND limit --expect "${marker}")
  endforeach ()
  add_test(NAME "paraview.${name}"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/run_gui_test.py"
      "$<TARGET_FILE:ParaView::paraview>" "${CMAKE_CURRENT_SOURCE_DIR}/../GUI/${events}" ${limit}
      --timeout ${arg_TIMEOUT})
  set_tests_properties("paraview.${name}" PROPERTIES
    LABELS "paraview"
    TIMEOUT ${arg_TIMEOUT}
    FAIL_REGULAR_EXPRESSION "ERR\\|;Traceback;GUI TEST FAILED"
    ENVIRONMENT "${sparsevr_test_environment};TMPDIR=${sparsevr_test_temp_dir}"
    # the GUI tests share the test run's X display, and AbortInGUI clicks at screen coordinates
    # (xdotool): two paraview windows at once take each other's clicks and focus
    RESOURCE_LOCK x_display_windows)
endfunction ()

function (sparsevr_add_pvbatch_test name script)
  sparsevr_add_python_test(${name} ${script} CLIENT pvbatch ${ARGN})
endfunction ()

sparsevr_add_pvbatch_test(PluginLoads TestPluginLoads.py)
sparsevr_add_pvbatch_test(SyntheticScene TestSyntheticScene.py)
sparsevr_add_pvbatch_test(SeedDatasets TestSeedDatasets.py)
sparsevr_add_pvbatch_test(SeedEditor TestSeedEditor.py)
sparsevr_add_pvbatch_test(PaintedClassesRendering TestPaintedClassesRendering.py)
sparsevr_add_pvbatch_test(PanelHints TestPanelHints.py)
sparsevr_add_pvbatch_test(ClassificationAccuracy TestClassificationAccuracy.py)
sparsevr_add_pvbatch_test(BadInput TestBadInput.py)
sparsevr_add_pvbatch_test(SceneRendering TestSceneRendering.py)
sparsevr_add_pvbatch_test(HierarchicalCSCFeatures TestHierarchicalCSCFeatures.py)
sparsevr_add_pvbatch_test(HierarchicalCSCBadInput TestHierarchicalCSCBadInput.py)
sparsevr_add_pvbatch_test(CSCFriendlyGrid TestCSCFriendlyGrid.py)
sparsevr_add_pvbatch_test(DefaultFeaturesPlan TestDefaultFeaturesPlan.py)
sparsevr_add_pvbatch_test(BlockwiseCSC TestBlockwiseCSC.py)
sparsevr_add_python_test(ClientServer TestClientServer.py CLIENT pvpython)
sparsevr_add_python_test(SeedEditorInputDirection TestSeedEditorInputDirection.py CLIENT pvpython)
sparsevr_add_python_test(GUILoads TestGUILoads.py CLIENT paraview)
sparsevr_add_pvbatch_test(ProbabilisticVolume TestProbabilisticVolume.py)
sparsevr_add_pvbatch_test(ProbabilisticVolumeEditing TestProbabilisticVolumeEditing.py)
sparsevr_add_pvbatch_test(ProbabilisticVolumeBadInput TestProbabilisticVolumeBadInput.py)
sparsevr_add_python_test(ProbabilisticVolumeClientServer TestProbabilisticVolumeClientServer.py CLIENT pvpython)
sparsevr_add_python_test(ProbabilisticVolumeGUI TestProbabilisticVolumeGUI.py CLIENT paraview)
sparsevr_add_pvbatch_test(ProbabilisticVolumeCTTooth TestProbabilisticVolumeCTTooth.py)
sparsevr_add_pvbatch_test(ProbabilisticVolumeForest TestProbabilisticVolumeForest.py)
sparsevr_add_pvbatch_test(IntensityFeatures TestIntensityFeatures.py)
# glibc fills freed memory, so that a walk into a deleted executive (the refused filter upstream
# of a shown Probabilistic Volume) crashes instead of reading memory that still looks valid
set_property(TEST pvbatch.IntensityFeatures APPEND PROPERTY ENVIRONMENT "MALLOC_PERTURB_=165")
sparsevr_add_pvbatch_test(ForestClassifier TestForestClassifier.py)
sparsevr_add_pvbatch_test(ForestSlicePrediction TestForestSlicePrediction.py)
sparsevr_add_pvbatch_test(ForestStreaming TestForestStreaming.py)
sparsevr_add_pvbatch_test(ForestPreview TestForestPreview.py)
sparsevr_add_pvbatch_test(ForestStreamingAuto TestForestStreamingAuto.py)
set_property(TEST pvbatch.ForestStreamingAuto APPEND PROPERTY ENVIRONMENT "SPARSEVR_MEMORY_LIMIT=40M")
sparsevr_add_pvbatch_test(ProbabilityPrecision TestProbabilityPrecision.py)
sparsevr_add_pvbatch_test(ApplyForest TestApplyForest.py)
sparsevr_add_pvbatch_test(ForestBadInput TestForestBadInput.py)
sparsevr_add_pvbatch_test(ForestDice TestForestDice.py)
sparsevr_add_pvbatch_test(Stability TestStability.py)

# Reliability: one regression test per defect of the hostile-input audit, and a fuzz sample
sparsevr_add_pvbatch_test(MemoryGuard TestMemoryGuard.py)
sparsevr_add_pvbatch_test(ArraySelection TestArraySelection.py)
sparsevr_add_pvbatch_test(PythonStateClasses TestPythonStateClasses.py)
sparsevr_add_pvbatch_test(PaintingStateFormats TestPaintingStateFormats.py)
sparsevr_add_pvbatch_test(UnusedAtoms TestUnusedAtoms.py)
sparsevr_add_pvbatch_test(DuplicateClassNames TestDuplicateClassNames.py)
sparsevr_add_pvbatch_test(ClassArrayNames TestClassArrayNames.py)
sparsevr_add_pvbatch_test(DegenerateForest TestDegenerateForest.py)
sparsevr_add_pvbatch_test(SilentClamps TestSilentClamps.py)
sparsevr_add_pvbatch_test(ClearMessages TestClearMessages.py)
sparsevr_add_pvbatch_test(FilterBankFeatures TestFilterBankFeatures.py)
sparsevr_add_pvbatch_test(FeatureRanges TestFeatureRanges.py)
sparsevr_add_pvbatch_test(ObliqueAndFarStrokes TestObliqueAndFarStrokes.py)

# the whole pipeline on several ranks, compared with one rank
sparsevr_add_pvbatch_test(MPIReference TestMPIReference.py)
set_tests_properties(pvbatch.MPIReference PROPERTIES FIXTURES_SETUP mpi_reference)
if (MPIEXEC_EXECUTABLE)
  sparsevr_add_mpi_test(Pipeline TestMPIPipeline.py RANKS 2)
  sparsevr_add_mpi_test(Pipeline TestMPIPipeline.py RANKS 3)
  sparsevr_add_mpi_test(ForestStreaming TestMPIForestStreaming.py RANKS 2)
  sparsevr_add_mpi_test(ForestStreaming TestMPIForestStreaming.py RANKS 3)
  sparsevr_add_mpi_test(ForestStreamingAuto TestMPIForestStreamingAuto.py RANKS 2)
  sparsevr_add_mpi_test(ForestStreamingPieces TestMPIForestStreamingPieces.py RANKS 2 SYMMETRIC)
  sparsevr_add_mpi_test(ForestStreamingPieces TestMPIForestStreamingPieces.py RANKS 3 SYMMETRIC)
  sparsevr_add_mpi_test(ForestStreamingAbort TestMPIForestStreamingAbort.py RANKS 2 SYMMETRIC)
  set_property(TEST mpi2.ForestStreamingAuto APPEND PROPERTY ENVIRONMENT "SPARSEVR_MEMORY_LIMIT=12M")
  sparsevr_add_mpi_test(Symmetric TestMPISymmetric.py RANKS 2 SYMMETRIC)
  sparsevr_add_mpi_test(DefaultFeaturesPlan TestMPIDefaultFeaturesPlan.py RANKS 2 SYMMETRIC)
  sparsevr_add_mpi_test(Abort TestMPIAbort.py RANKS 2 SYMMETRIC)
  sparsevr_add_mpi_test(ClientServer TestMPIClientServer.py RANKS 2 CLIENT pvpython)
  # the Probabilistic Volume of a volume split over ranks matches one rank's baseline image
  sparsevr_add_mpi_test(ProbabilisticVolumeForest TestProbabilisticVolumeForest.py RANKS 2)
  set_tests_properties(mpi2.ProbabilisticVolumeForest PROPERTIES FIXTURES_REQUIRED "")
else ()
  message(WARNING "mpiexec was not found (Debian: openmpi-bin): the MPI tests are not added.")
endif ()

sparsevr_add_pvbatch_test(Abort TestAbort.py)
sparsevr_add_pvbatch_test(ReadmeExample TestReadmeExample.py)
sparsevr_add_pvbatch_test(Demo TestDemo.py TIMEOUT 900)
sparsevr_add_gui_events_test(PaintingGUI PaintThreeClasses.xml MAX_ACTIONS 12)
sparsevr_add_gui_events_test(PaintingSlicesGUI PaintOnSlices.xml)
sparsevr_add_gui_events_test(PredictionOverlayGUI PredictionOverlay.xml)
sparsevr_add_gui_events_test(DeferredVolumeUpdateGUI DeferredVolumeUpdate.xml
  EXPECT "SPARSEVR-GUI-CHECKS-PASSED" "the 3D view shows an older classification, 4 edit(s) behind" "4 edit(s) in one update")
sparsevr_add_gui_events_test(InterruptedVolumeUpdateGUI InterruptedVolumeUpdate.xml
  EXPECT "SPARSEVR-GUI-CHECKS-PASSED" "The 3D view is out of date: a stroke stopped its update"
  "the 3D view is out of date (its update was stopped by a stroke)" "(after 1 update(s) stopped by a stroke)")
sparsevr_add_gui_events_test(VolumePreviewGUI VolumePreview.xml
  EXPECT "SPARSEVR-GUI-CHECKS-PASSED" "3D view: a preview at 1/2 resolution" "Its preview at 1/2 resolution came")
sparsevr_add_gui_events_test(UndoKeyboardGUI UndoKeyboard.xml)
sparsevr_add_gui_events_test(OrthoCloseUndoGUI OrthoCloseUndo.xml)
sparsevr_add_gui_events_test(RenameCollisionGUI RenameCollision.xml)
sparsevr_add_gui_events_test(ClassifyBeforeApplyGUI ClassifyBeforeApply.xml)
sparsevr_add_gui_events_test(LargeVolumeClassifyGUI LargeVolumeClassify.xml
  EXPECT "SPARSEVR-GUI-CHECKS-PASSED" "Classify uses Filter Bank Features alone on this 32x32x32 volume")
sparsevr_add_gui_events_test(CSCFirstClassifyGUI CSCFirstClassify.xml
  EXPECT "SPARSEVR-GUI-CHECKS-PASSED" "Classify puts Hierarchical CSC Features before Filter Bank Features on this 32x32x32 volume")
sparsevr_add_gui_events_test(ObliquePaintingGUI PaintObliqueVolume.xml
  EXPECT "SPARSEVR-GUI-CHECKS-PASSED" "oblique.vti has a direction matrix")
sparsevr_add_gui_events_test(EditClassGUI EditClass.xml)
sparsevr_add_gui_events_test(ClassesGUI EditClasses.xml)
sparsevr_add_gui_events_test(PaintAndSaveGUI PaintAndSave.xml)
sparsevr_add_gui_events_test(AbortInGUI AbortInGUI.xml
  EXPECT "SPARSEVR-GUI-CHECKS-PASSED" "(button enabled)")
