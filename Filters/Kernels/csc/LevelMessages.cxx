#include "csc/LevelMessages.h"

#include <sstream>

namespace sparsevr
{
namespace csc
{

std::string zeroSolutionMessage(int m, double lambda, double lambdaMax)
{
  std::ostringstream msg;
  msg << "At level " << m + 1 << ", Lambda (" << lambda << ") is at least lambda_max (" << lambdaMax
      << ") of the level's input for its atoms, so every sparse map is zero "
      << "and the features would be empty: use a Lambda well below " << lambdaMax << ".";
  return msg.str();
}

std::string constantInputMessage(int m, double value, const HierarchicalParameters& p, double previousLambdaMax)
{
  std::ostringstream msg;
  if (m == 0)
  {
    msg << "The volume is constant (every voxel is " << value
        << "): CSC features describe structure, and there is none to describe.";
    return msg.str();
  }
  msg << "Level " << m << "'s reconstruction is constant, so level " << m + 1
      << " has nothing to code: its sparse maps stayed zero. Either Lambda (" << p.lambda
      << ") is too large for this volume (level " << m << "'s lambda_max was " << previousLambdaMax << ")";
  if (p.rho > 0.0)
  {
    msg << " or the fixed Rho (" << p.rho << ") is too far from the problem's scale for " << p.codingIterations
        << " coding iterations to move the maps (set Rho to 0 for the adaptive penalty)";
  }
  msg << "; try a smaller Lambda, fewer Levels, or Hierarchical off.";
  return msg.str();
}

} // namespace csc
} // namespace sparsevr
