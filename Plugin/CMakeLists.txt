# One plugin collects the VTK modules of Filters/ and Representations/ and the server-manager XML
# of XML/ (one file per proxy family).
set(sparsevr_xml_dir "${CMAKE_CURRENT_SOURCE_DIR}/../XML")
set(sparsevr_server_manager_xmls
  "${sparsevr_xml_dir}/SyntheticSceneSource.xml"
  "${sparsevr_xml_dir}/SeedDatasets.xml"
  "${sparsevr_xml_dir}/SeedEditor.xml"
  "${sparsevr_xml_dir}/HierarchicalCSCFeatures.xml"
  "${sparsevr_xml_dir}/IntensityFeatures.xml"
  "${sparsevr_xml_dir}/ForestClassification.xml"
  "${sparsevr_xml_dir}/ClassificationAccuracy.xml"
  "${sparsevr_xml_dir}/ProbabilisticVolumeRepresentation.xml")

paraview_add_plugin(SparseVR
  REQUIRED_ON_CLIENT
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES SparseVR::Filters SparseVR::Representations
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/vtk.module"
               "${CMAKE_CURRENT_SOURCE_DIR}/../Representations/vtk.module"
  # importable as `import sparsevr_volume` once the plugin is loaded (pvpython, pvbatch, GUI)
  PYTHON_MODULES sparsevr_volume.py
  SERVER_MANAGER_XML ${sparsevr_server_manager_xmls})
