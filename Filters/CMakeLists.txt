# The VTK module: each class reads its properties, calls a kernel from Kernels/ and attaches the
# resulting arrays. Numerics belong in Kernels/, not here.
set(classes
  vtkApplyForest
  vtkClassificationAccuracy
  vtkDefaultFeaturesPlan
  vtkFilterBankFeatures
  vtkForestClassifier
  vtkHierarchicalCSCFeatures
  vtkIntensityFeatures
  vtkScribbleSeeds
  vtkSeedEditor
  vtkSeedsFromLabels
  vtkSparseVRKeys
  vtkSyntheticSceneSource)

set(private_classes
  vtkFeatureFamilyChoice
  vtkForestHelpers
  vtkForestStream
  vtkSparseVRCommunicator
  vtkSparseVRDataUtilities
  vtkSparseVRParallel
  vtkSparseVRStreamingExecutive)

set(private_headers
  vtkSparseVRKernelProgress.h)

vtk_module_add_module(SparseVR::Filters
  FORCE_STATIC # linked into the one plugin library, so loading it needs no other SparseVR library
  CLASSES ${classes}
  PRIVATE_CLASSES ${private_classes}
  PRIVATE_HEADERS ${private_headers})
# RenderKernels: the Seed Editor gives uncoloured classes the Probabilistic Volume's default colours.
vtk_module_link(SparseVR::Filters PRIVATE SparseVR::Kernels SparseVR::RenderKernels)
