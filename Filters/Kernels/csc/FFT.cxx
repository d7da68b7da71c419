#include "csc/FFT.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <new>
#include <string>
#include <tuple>

#include <sys/stat.h>
#include <unistd.h>

namespace sparsevr
{
namespace csc
{
std::mutex& plannerMutex()
{
  static std::mutex m;
  return m;
}

namespace
{

struct PlannerState
{
  bool measure = true;
  unsigned timedRigour = FFTW_MEASURE; // FFTW_PATIENT with SPARSEVR_FFTW_PLANNER=patient
  bool wisdomLoaded = false;
  std::string wisdomFile;
  std::map<std::tuple<int, int, int, unsigned>, PlanPair> plans;

  PlannerState()
  {
    const char* mode = std::getenv("SPARSEVR_FFTW_PLANNER");
    if (mode && (std::strcmp(mode, "estimate") == 0 || std::strcmp(mode, "ESTIMATE") == 0))
    {
      this->measure = false;
    }
    if (mode && (std::strcmp(mode, "patient") == 0 || std::strcmp(mode, "PATIENT") == 0))
    {
      this->timedRigour = FFTW_PATIENT;
    }
    const char* path = std::getenv("SPARSEVR_FFTW_WISDOM");
    if (path)
    {
      if (std::strcmp(path, "off") != 0 && std::strcmp(path, "0") != 0 && path[0] != '\0')
      {
        this->wisdomFile = path;
      }
    }
    else
    {
      const char* cache = std::getenv("XDG_CACHE_HOME");
      const char* home = std::getenv("HOME");
      std::string dir;
      if (cache && cache[0] != '\0')
      {
        dir = std::string(cache) + "/sparsevr";
      }
      else if (home && home[0] != '\0')
      {
        dir = std::string(home) + "/.cache/sparsevr";
      }
      if (!dir.empty())
      {
        this->wisdomFile = dir + "/fftw3f.wisdom";
      }
    }
  }
};

PlannerState& state()
{
  static PlannerState s;
  return s;
}

void makeParentDirectories(const std::string& file)
{
  for (std::size_t pos = 1; (pos = file.find('/', pos)) != std::string::npos; ++pos)
  {
    ::mkdir(file.substr(0, pos).c_str(), 0755); // existing folders make this fail harmlessly
  }
}

// Written to a temporary file and renamed, so that processes planning at the same time never
// read a half-written file.
void saveWisdom(const std::string& file)
{
  makeParentDirectories(file);
  const std::string temporary = file + ".tmp." + std::to_string(static_cast<long>(::getpid()));
  if (fftwf_export_wisdom_to_filename(temporary.c_str()))
  {
    if (std::rename(temporary.c_str(), file.c_str()) != 0)
    {
      std::remove(temporary.c_str());
    }
  }
}
} // namespace

void setMeasurePlanning(bool measure)
{
  std::lock_guard<std::mutex> lock(plannerMutex());
  state().measure = measure;
}

bool measurePlanning()
{
  std::lock_guard<std::mutex> lock(plannerMutex());
  return state().measure;
}

unsigned plannerFlags()
{
  std::lock_guard<std::mutex> lock(plannerMutex());
  return state().measure ? state().timedRigour : FFTW_ESTIMATE;
}

const char* plannerName()
{
  const unsigned flags = plannerFlags();
  return flags == FFTW_ESTIMATE ? "estimate" : (flags == FFTW_PATIENT ? "patient" : "measure");
}

const char* wisdomPath()
{
  return state().wisdomFile.c_str();
}

const PlanPair& plansFor(const Shape& shape)
{
  std::lock_guard<std::mutex> lock(plannerMutex());
  PlannerState& s = state();
  const unsigned flags = s.measure ? s.timedRigour : FFTW_ESTIMATE;
  const auto key = std::make_tuple(shape.nx, shape.ny, shape.nz, flags);
  auto found = s.plans.find(key);
  if (found != s.plans.end())
  {
    return found->second;
  }
  if (s.measure && !s.wisdomLoaded)
  {
    s.wisdomLoaded = true;
    if (!s.wisdomFile.empty())
    {
      fftwf_import_wisdom_from_filename(s.wisdomFile.c_str()); // a missing file is fine
    }
  }
  // Planning overwrites the array, so it gets its own; 64-byte alignment matches every buffer
  // this module hands out.
  AlignedFloats scratch(shape.bufferFloats());
  float* r = scratch.data();
  auto* c = reinterpret_cast<fftwf_complex*>(r);
  // Bounds the planning time of large shapes; the choice is then kept in wisdom.
  fftwf_set_timelimit(s.measure ? 20.0 : FFTW_NO_TIMELIMIT);
  PlanPair p;
  // FFTW takes dimensions slowest first: (nz, ny, nx) for x-fastest storage.
  if (s.measure)
  {
    p.forward = fftwf_plan_dft_r2c_3d(shape.nz, shape.ny, shape.nx, r, c, flags | FFTW_WISDOM_ONLY);
    p.inverse = fftwf_plan_dft_c2r_3d(shape.nz, shape.ny, shape.nx, c, r, flags | FFTW_WISDOM_ONLY);
  }
  const bool fromWisdom = p.forward && p.inverse;
  if (!p.forward)
  {
    p.forward = fftwf_plan_dft_r2c_3d(shape.nz, shape.ny, shape.nx, r, c, flags);
  }
  if (!p.inverse)
  {
    p.inverse = fftwf_plan_dft_c2r_3d(shape.nz, shape.ny, shape.nx, c, r, flags);
  }
  if (!p.forward || !p.inverse)
  {
    throw std::bad_alloc();
  }
  if (s.measure && !fromWisdom && !s.wisdomFile.empty())
  {
    saveWisdom(s.wisdomFile);
  }
  return s.plans.emplace(key, p).first->second;
}

void forward(const PlanPair& plans, float* buffer)
{
  fftwf_execute_dft_r2c(plans.forward, buffer, reinterpret_cast<fftwf_complex*>(buffer));
}

void inverse(const PlanPair& plans, float* buffer)
{
  fftwf_execute_dft_c2r(plans.inverse, reinterpret_cast<fftwf_complex*>(buffer), buffer);
}

SpectrumStack::SpectrumStack(const Shape& shape, int count)
  : SpectrumStack(shape, count, shape.bufferFloats())
{
}

SpectrumStack::SpectrumStack(const Shape& shape, int count, std::size_t strideFloats)
  : Grid(shape)
  , Count(count)
  , Stride((strideFloats + 15) / 16 * 16)
  , Storage(this->Stride * static_cast<std::size_t>(count))
{
}

void SpectrumStack::clear()
{
  if (this->Storage.size() > 0)
  {
    std::memset(this->Storage.data(), 0, this->Storage.size() * sizeof(float));
  }
}

void toPadded(const Shape& shape, const float* dense, float* padded)
{
  const std::size_t row = shape.paddedRow();
  const std::size_t rows = static_cast<std::size_t>(shape.ny) * static_cast<std::size_t>(shape.nz);
  for (std::size_t r = 0; r < rows; ++r)
  {
    const float* in = dense + r * static_cast<std::size_t>(shape.nx);
    float* out = padded + r * row;
    std::memcpy(out, in, static_cast<std::size_t>(shape.nx) * sizeof(float));
    for (std::size_t i = static_cast<std::size_t>(shape.nx); i < row; ++i)
    {
      out[i] = 0.0f;
    }
  }
}

void fromPadded(const Shape& shape, const float* padded, float* dense, float scale)
{
  const std::size_t row = shape.paddedRow();
  const std::size_t rows = static_cast<std::size_t>(shape.ny) * static_cast<std::size_t>(shape.nz);
  const std::size_t nx = static_cast<std::size_t>(shape.nx);
  for (std::size_t r = 0; r < rows; ++r)
  {
    const float* in = padded + r * row;
    float* out = dense + r * nx;
    for (std::size_t i = 0; i < nx; ++i)
    {
      out[i] = in[i] * scale;
    }
  }
}

int fftFriendlySize(int n)
{
  for (int m = n < 1 ? 1 : n;; ++m)
  {
    int r = m;
    for (int p : { 2, 3, 5, 7 })
    {
      while (r % p == 0)
      {
        r /= p;
      }
    }
    if (r == 1)
    {
      return m;
    }
  }
}

} // namespace csc
} // namespace sparsevr
