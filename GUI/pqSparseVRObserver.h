// A VTK observer that calls a C++ callable: the Qt tools of SparseVR watch VTK objects (filters'
// progress, interactors' mouse events) and need the event's vtkCommand to stop it from reaching
// lower-priority observers (e.g. the camera interaction while painting).
#ifndef pqSparseVRObserver_h
#define pqSparseVRObserver_h

#include "vtkCommand.h"

#include <functional>

class pqSparseVRObserver : public vtkCommand
{
public:
  using Callback = std::function<void(vtkObject* caller, unsigned long event, vtkCommand* command)>;
  static pqSparseVRObserver* New() { return new pqSparseVRObserver; }
  vtkTypeMacro(pqSparseVRObserver, vtkCommand);

  void SetCallback(Callback callback) { this->Function = std::move(callback); }

  void Execute(vtkObject* caller, unsigned long event, void*) override
  {
    if (this->Function)
    {
      this->Function(caller, event, this);
    }
  }

private:
  pqSparseVRObserver() = default;
  Callback Function;
};

#endif
