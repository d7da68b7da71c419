#include "vtkSparseVRStreamingExecutive.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkSparseVRStreamingExecutive);

int vtkSparseVRStreamingExecutive::UpdateData(int outputPort)
{
  const int done = this->Superclass::UpdateData(outputPort);
  if (!done)
  {
    // the loop in vtkStreamingDemandDrivenPipeline::Update repeats while this is set, and after
    // a failed iteration it no longer calls the algorithm that would clear it
    this->ContinueExecuting = 0;
  }
  return done;
}
