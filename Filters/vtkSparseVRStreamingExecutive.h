// The executive of the filters that stream through VTK's CONTINUE_EXECUTING loop (the Forest
// Classifier's slabs). VTK repeats an update while the algorithm leaves CONTINUE_EXECUTING set,
// and only the algorithm's own REQUEST_DATA clears it; when an input fails mid-stream (a producer
// refuses a slab, e.g. for memory), that REQUEST_DATA is never called again and the loop spins for
// ever without asking anyone for anything (pvbatch.ForestStreaming, with a producer that fails
// on one slab, hung until its 300 s timeout).
// This executive ends the loop at the first failed iteration, so the update fails with the
// producer's error and returns; the algorithm continues or restarts its stream at the next
// update. A vtkPVCompositeDataPipeline, so that ParaView's server manager keeps it (it replaces
// executives that are not one). Not wrapped: the filters create it, users do not.
#ifndef vtkSparseVRStreamingExecutive_h
#define vtkSparseVRStreamingExecutive_h

#include "vtkPVCompositeDataPipeline.h"

class vtkSparseVRStreamingExecutive : public vtkPVCompositeDataPipeline
{
public:
  static vtkSparseVRStreamingExecutive* New();
  vtkTypeMacro(vtkSparseVRStreamingExecutive, vtkPVCompositeDataPipeline);

  /// The superclass's, and a failure ends a CONTINUE_EXECUTING loop.
  int UpdateData(int outputPort) override;

protected:
  vtkSparseVRStreamingExecutive() = default;
  ~vtkSparseVRStreamingExecutive() override = default;

private:
  vtkSparseVRStreamingExecutive(const vtkSparseVRStreamingExecutive&) = delete;
  void operator=(const vtkSparseVRStreamingExecutive&) = delete;
};

#endif
