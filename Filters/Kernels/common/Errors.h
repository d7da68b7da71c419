#pragma once
// Kernels report bad input with InputError (its message is shown to the user as is, so it says
// what is wrong and what to do) and stop with Cancelled when the caller asks them to abort.

#include <stdexcept>
#include <string>

namespace sparsevr
{

class InputError : public std::runtime_error
{
public:
  explicit InputError(const std::string& what)
    : std::runtime_error(what)
  {
  }
};

class Cancelled : public std::runtime_error
{
public:
  Cancelled()
    : std::runtime_error("cancelled by the user")
  {
  }
};

} // namespace sparsevr
