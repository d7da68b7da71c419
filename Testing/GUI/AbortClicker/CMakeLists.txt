# A test-only GUI plugin for paraview.AbortInGUI: at a chosen progress of a chosen filter it clicks
# the progress bar's abort button through the X server (xdotool), as a user's mouse would.
set(CMAKE_AUTOMOC ON)
find_package(Qt5 REQUIRED COMPONENTS Widgets)
paraview_plugin_add_auto_start(
  CLASS_NAME pqSparseVRTestAbortClicker
  INTERFACES interfaces
  SOURCES sources)
paraview_add_plugin(SparseVRTestAbortClicker
  REQUIRED_ON_CLIENT
  VERSION "1.0"
  UI_INTERFACES ${interfaces}
  SOURCES ${sources} pqSparseVRTestAbortClicker.cxx pqSparseVRTestAbortClicker.h)
target_link_libraries(SparseVRTestAbortClicker PRIVATE ParaView::pqApplicationComponents Qt5::Widgets)
