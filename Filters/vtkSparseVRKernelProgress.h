// Connects a kernel's sparsevr::Progress to a VTK algorithm: progress events and the abort flag
// that ParaView's progress bar sets. On several ranks an abort must stop every rank at the same
// point, so there the kernels never see it (local = false) and the adapters check it together
// at their collective stages (vtkSparseVRParallel::AbortRequested).
#ifndef vtkSparseVRKernelProgress_h
#define vtkSparseVRKernelProgress_h

#include "common/Progress.h"
#include "vtkAlgorithm.h"

class vtkSparseVRKernelProgress : public sparsevr::Progress
{
public:
  explicit vtkSparseVRKernelProgress(vtkAlgorithm* algorithm, bool local = true)
    : Algorithm(algorithm)
    , Local(local)
  {
  }
  void report(double fraction) override { this->Algorithm->UpdateProgress(fraction); }
  bool cancelRequested() override { return this->Local && this->Algorithm->GetAbortExecute() != 0; }

private:
  vtkAlgorithm* Algorithm;
  bool Local;
};

#endif
