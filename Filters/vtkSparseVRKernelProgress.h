// Connects a kernel's sparsevr::Progress to a VTK algorithm: progress events and the abort flag
// that ParaView's progress bar sets.
#ifndef vtkSparseVRKernelProgress_h
#define vtkSparseVRKernelProgress_h

#include "common/Progress.h"
#include "vtkAlgorithm.h"

class vtkSparseVRKernelProgress : public sparsevr::Progress
{
public:
  explicit vtkSparseVRKernelProgress(vtkAlgorithm* algorithm)
    : Algorithm(algorithm)
  {
  }
  void report(double fraction) override { this->Algorithm->UpdateProgress(fraction); }
  bool cancelRequested() override { return this->Algorithm->GetAbortExecute() != 0; }

private:
  vtkAlgorithm* Algorithm;
};

#endif
