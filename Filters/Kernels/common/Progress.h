#pragma once
// The bridge from long-running kernels to whoever runs them (a VTK filter's UpdateProgress and
// abort flag, a benchmark, a test). Kernels call it only from the thread that called them,
// between parallel regions, because VTK's progress events are not thread-safe.

#include "common/Errors.h"

namespace sparsevr
{

class Progress
{
public:
  virtual ~Progress() = default;
  // fraction of the whole job done, in [0, 1]
  virtual void report(double fraction) = 0;
  virtual bool cancelRequested() = 0;
};

// A sub-range [begin, end] of a parent's progress, so nested stages report in their own [0, 1].
// A null parent makes every call a no-op.
class ProgressRange
{
public:
  ProgressRange(Progress* parent, double begin = 0.0, double end = 1.0)
    : Parent(parent)
    , Begin(begin)
    , End(end)
  {
  }
  ProgressRange sub(double begin, double end) const
  {
    return ProgressRange(this->Parent, this->map(begin), this->map(end));
  }
  void report(double fraction) const
  {
    if (this->Parent)
    {
      this->Parent->report(this->map(fraction));
    }
  }
  // Throws Cancelled when an abort was requested; call it at natural checkpoints.
  void checkpoint() const
  {
    if (this->Parent && this->Parent->cancelRequested())
    {
      throw Cancelled();
    }
  }
  void reportAndCheck(double fraction) const
  {
    this->report(fraction);
    this->checkpoint();
  }
  Progress* parent() const { return this->Parent; }

private:
  double map(double f) const
  {
    f = f < 0.0 ? 0.0 : (f > 1.0 ? 1.0 : f);
    return this->Begin + (this->End - this->Begin) * f;
  }
  Progress* Parent;
  double Begin;
  double End;
};

} // namespace sparsevr
