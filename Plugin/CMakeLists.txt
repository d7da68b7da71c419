# One plugin collects the VTK modules of Filters/ and Representations/ and the server-manager XML
# of XML/ (one file per proxy family).
set(sparsevr_xml_dir "${CMAKE_CURRENT_SOURCE_DIR}/../XML")
set(sparsevr_server_manager_xmls
  "${sparsevr_xml_dir}/SyntheticSceneSource.xml"
  "${sparsevr_xml_dir}/SeedDatasets.xml"
  "${sparsevr_xml_dir}/SeedEditor.xml"
  "${sparsevr_xml_dir}/HierarchicalCSCFeatures.xml"
  "${sparsevr_xml_dir}/IntensityFeatures.xml"
  "${sparsevr_xml_dir}/FilterBankFeatures.xml"
  "${sparsevr_xml_dir}/ForestClassification.xml"
  "${sparsevr_xml_dir}/ClassificationAccuracy.xml"
  "${sparsevr_xml_dir}/DefaultFeaturesPlan.xml"
  "${sparsevr_xml_dir}/ProbabilisticVolumeRepresentation.xml")

# The Qt part (GUI/): ParaView instantiates these in the GUI only; pvpython, pvbatch and pvserver
# load the same library and never create them.
set(CMAKE_AUTOMOC ON)
set(sparsevr_ui_interfaces)
set(sparsevr_ui_sources)
paraview_plugin_add_dock_window(
  CLASS_NAME pqSparseVRPaintingPanel
  DOCK_AREA Right
  INTERFACES interfaces
  SOURCES sources)
list(APPEND sparsevr_ui_interfaces ${interfaces})
list(APPEND sparsevr_ui_sources ${sources})
foreach (behavior IN ITEMS pqSparseVRAbortBehavior pqSparseVRUnchangedSlicesBehavior)
  paraview_plugin_add_auto_start(
    CLASS_NAME ${behavior}
    INTERFACES interfaces
    SOURCES sources)
  list(APPEND sparsevr_ui_interfaces ${interfaces})
  list(APPEND sparsevr_ui_sources ${sources})
endforeach ()
paraview_plugin_add_property_widget(
  KIND WIDGET
  TYPE "sparsevr_class_picker"
  CLASS_NAME pqSparseVRClassPickerWidget
  INTERFACES interfaces
  SOURCES sources)
list(APPEND sparsevr_ui_interfaces ${interfaces})
list(APPEND sparsevr_ui_sources ${sources})

paraview_add_plugin(SparseVR
  REQUIRED_ON_CLIENT
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES SparseVR::Filters SparseVR::Representations
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/vtk.module"
               "${CMAKE_CURRENT_SOURCE_DIR}/../Representations/vtk.module"
  # importable as `import sparsevr_volume` once the plugin is loaded (pvpython, pvbatch, GUI)
  PYTHON_MODULES sparsevr_volume.py
  SERVER_MANAGER_XML ${sparsevr_server_manager_xmls}
  UI_INTERFACES ${sparsevr_ui_interfaces}
  SOURCES ${sparsevr_ui_sources})
target_link_libraries(SparseVR PRIVATE SparseVR::GUI)
