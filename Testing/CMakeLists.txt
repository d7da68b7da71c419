# Unit tests of the VTK-free kernels (GoogleTest), pvbatch tests of the plugin (with baseline
# images), and benchmarks (built here, run by hand: they print figures, they do not assert).
find_package(GTest REQUIRED)
include(GoogleTest)

# The team's real volumes live beside the checkout; tests that read them skip when absent.
set(SPARSEVR_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data"
  CACHE PATH "Folder with the team's real volumes (ct-tooth.vti, em-membranes.vti, flair-lesion.vti)")

add_subdirectory(Cxx)
add_subdirectory(Python)
add_subdirectory(Fuzz)
add_subdirectory(Benchmarks)
