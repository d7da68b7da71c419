# SparseVR's Qt part (ParaView GUI only): the painting panel and its tools, the one-step
# Classify, live update, the Probabilistic Volume's class picker, the abort behaviour and the
# behaviour that keeps Orthographic Slice Views from re-slicing unchanged displays. A static
# library linked into the one SparseVR plugin, whose CMakeLists registers these classes with
# ParaView's plugin macros (dock window, auto-start, property widget).
find_package(Qt5 REQUIRED COMPONENTS Widgets)

set(sparsevr_gui_classes
  pqSparseVRAbortBehavior
  pqSparseVRClassColors
  pqSparseVRClassPickerWidget
  pqSparseVRLiveUpdate
  pqSparseVRPaintTool
  pqSparseVRPaintingPanel
  pqSparseVRPipelineBuilder
  pqSparseVRSliceOverlay
  pqSparseVRSlicePlane
  pqSparseVRUnchangedSlicesBehavior)

set(sparsevr_gui_sources pqSparseVRObserver.h)
foreach (class IN LISTS sparsevr_gui_classes)
  list(APPEND sparsevr_gui_sources ${class}.cxx ${class}.h)
endforeach ()

add_library(SparseVRGUI STATIC ${sparsevr_gui_sources})
add_library(SparseVR::GUI ALIAS SparseVRGUI)
set_target_properties(SparseVRGUI PROPERTIES
  AUTOMOC ON
  POSITION_INDEPENDENT_CODE ON)
target_include_directories(SparseVRGUI PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(SparseVRGUI
  PUBLIC
    ParaView::pqApplicationComponents
    Qt5::Widgets
  PRIVATE
    ParaView::RemotingViews
    VTK::RenderingCore
    SparseVR::RenderKernels)
