cmake_minimum_required(VERSION 3.16)
# C is required as well: ParaView's package runs C try-compiles (HDF5) and asks for MPI's C part.
project(SparseVR VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(SPARSEVR_BUILD_TESTING "Build SparseVR's unit tests, pvbatch tests and benchmarks" ON)

# before ParaView: its plugin macros for Qt parts need CMAKE_INSTALL_INCLUDEDIR
include(GNUInstallDirs)
find_package(ParaView 5.11 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3F REQUIRED IMPORTED_TARGET fftw3f)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

# The numerical kernels are plain C++ (no VTK); the VTK modules and the unit tests link them.
add_subdirectory(Filters/Kernels)
add_subdirectory(Representations/Kernels)
# The Qt part (painting panel, Classify, abort, class picker), linked into the plugin.
add_subdirectory(GUI)

set("_paraview_plugin_default_SparseVR" ON)
set(sparsevr_plugin_files "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin")
if (SPARSEVR_BUILD_TESTING)
  # a test-only GUI plugin (clicks the abort button through the X server); not shipped
  set("_paraview_plugin_default_SparseVRTestAbortClicker" ON)
  list(APPEND sparsevr_plugin_files "${CMAKE_CURRENT_SOURCE_DIR}/Testing/GUI/AbortClicker/paraview.plugin")
endif ()
paraview_plugin_scan(
  PLUGIN_FILES      ${sparsevr_plugin_files}
  PROVIDES_PLUGINS  plugins
  REQUIRES_MODULES  required_modules)

foreach (module IN LISTS required_modules)
  if (NOT TARGET "${module}")
    message(FATAL_ERROR "SparseVR needs the ParaView/VTK module ${module}, which this ParaView lacks.")
  endif ()
endforeach ()

paraview_plugin_build(
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
  PLUGINS ${plugins})

if (SPARSEVR_BUILD_TESTING)
  enable_testing()
  add_subdirectory(Testing)
endif ()
