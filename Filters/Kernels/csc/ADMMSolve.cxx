#include "csc/ADMMSolve.h"

namespace sparsevr
{
namespace csc
{

ADMMOutcome solveADMM(const ADMMSolver& solver, int iterationLimit, const std::function<void()>& checkpoint,
  const std::function<void(const IterationRecord&, int)>& record, const std::function<void(int)>& progress)
{
  ADMMOutcome outcome;
  for (int it = 0; it < iterationLimit; ++it)
  {
    if (checkpoint)
    {
      checkpoint();
    }
    const IterationRecord statistics = solver.step();
    outcome.iterations = it + 1;
    if (record)
    {
      record(statistics, outcome.iterations);
    }
    if (solver.zeroSolution())
    {
      outcome.stop = ADMMStop::ZeroSolution;
      return outcome;
    }
    if (solver.converged())
    {
      outcome.stop = ADMMStop::Converged;
      return outcome;
    }
    if (progress)
    {
      progress(outcome.iterations);
    }
  }
  return outcome;
}

} // namespace csc
} // namespace sparsevr
