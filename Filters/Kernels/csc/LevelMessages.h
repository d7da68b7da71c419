#pragma once
// The refusals of a level that has nothing to code, worded once for every coding domain (whole
// volume, blocks with halos, MPI slabs): the three coders throw them as InputError.

#include "csc/HierarchicalCSC.h"

#include <string>

namespace sparsevr
{
namespace csc
{

// Level m (0-based) found lambda >= lambda_max of its input: every sparse map would be zero.
std::string zeroSolutionMessage(int m, double lambda, double lambdaMax);

// Level m's (0-based) input is constant (every voxel is `value`): the volume itself at level 0,
// otherwise the reconstruction of level m - 1, whose lambda_max was `previousLambdaMax`.
std::string constantInputMessage(int m, double value, const HierarchicalParameters& p, double previousLambdaMax);

} // namespace csc
} // namespace sparsevr
