# The VTK module of the Probabilistic Volume representation. Numerics (the composition itself,
# the probability checks, the default transfer functions) live in Kernels/, which is built as
# its own static library by the top-level CMakeLists.txt.
set(classes
  vtkPVProbabilityClassInformation
  vtkProbabilisticVolumeCompositor
  vtkProbabilisticVolumeRepresentation
  vtkSMProbabilisticVolumeRepresentationProxy
  vtkSMProbabilityArrayListDomain
  vtkSMSparseVRArrayListDomain)

vtk_module_add_module(SparseVR::Representations
  FORCE_STATIC # linked into the one plugin library, like SparseVR::Filters
  CLASSES ${classes})
# SparseVR::Kernels for common/ArrayRoles.h: the array-list domain knows the label-like arrays
# the filters' adapters refuse to take by default
vtk_module_link(SparseVR::Representations PRIVATE SparseVR::RenderKernels SparseVR::Kernels)
