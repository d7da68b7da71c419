#pragma once
// The ADMM iteration to tolerance, written once (the shape of SPORCO's ADMM.solve): the solver
// supplies its step and its stopping tests, the driver owns the loop, the iteration count, the
// abort checkpoints and what stopped the run. Used by whole-volume, blockwise (per block) and
// slab coding through codeToTolerance (csc/HierarchicalCSC.h).

#include "csc/ADMM.h"

#include <functional>

namespace sparsevr
{
namespace csc
{

enum class ADMMStop : int
{
  IterationLimit = 0, // the limit was reached first
  Converged = 1,      // both normalised residuals fell below the tolerance
  ZeroSolution = 2,   // lambda >= lambda_max: every coefficient is zero, nothing left to iterate
};

struct ADMMOutcome
{
  int iterations = 0;
  ADMMStop stop = ADMMStop::IterationLimit;
};

struct ADMMSolver
{
  std::function<IterationRecord()> step; // one iteration (x-, y- and u-step), its statistics
  std::function<bool()> zeroSolution;    // asked after each step, before convergence
  std::function<bool()> converged;       // asked after each step that found no zero solution
};

// At most `iterationLimit` steps. Before each: checkpoint() (throws Cancelled on abort); after
// each: record(its statistics, iterations so far), then stop at a zero solution or convergence,
// else progress(iterations so far). Empty checkpoint/record/progress are skipped.
ADMMOutcome solveADMM(const ADMMSolver& solver, int iterationLimit, const std::function<void()>& checkpoint,
  const std::function<void(const IterationRecord&, int)>& record, const std::function<void(int)>& progress);

} // namespace csc
} // namespace sparsevr
