// Connects a kernel's sparsevr::Progress to a VTK algorithm: progress events and the abort flag
// that ParaView's progress bar sets. cancelRequested() asks vtkAlgorithm::CheckAbort(), which also
// answers true when an input arrived ABORTED (an upstream filter was stopped), and marks the
// output so that the executive empties it and flags it ABORTED: the next update runs again.
// AbortExecute stays set until whoever set it clears it (VTK's convention; the SparseVR GUI clears
// it when ParaView's update that was aborted has ended), so that the other output ports updated
// in the same request stop at once instead of computing again. On several ranks an abort must
// stop every rank at the same point, so there the kernels never see it (local = false) and the
// adapters check it together at their collective stages (vtkSparseVRParallel::AbortRequested).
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
  bool cancelRequested() override { return this->Local && this->Algorithm->CheckAbort(); }

private:
  vtkAlgorithm* Algorithm;
  bool Local;
};

#endif
