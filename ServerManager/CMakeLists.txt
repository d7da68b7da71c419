# Server-manager extensions (domains) for the XML of Filters/ and Representations/.
set(classes
  vtkSMStrictArrayListDomain)

vtk_module_add_module(SparseVR::ServerManager
  FORCE_STATIC # linked into the one plugin library, like the other SparseVR modules
  CLASSES ${classes})
