#include "scenes/SyntheticScenes.h"

#include "common/Errors.h"
#include "common/Random.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace sparsevr
{
namespace scenes
{
namespace
{

using Vec3 = std::array<double, 3>;

Vec3 operator+(const Vec3& a, const Vec3& b)
{
  return { a[0] + b[0], a[1] + b[1], a[2] + b[2] };
}
Vec3 operator-(const Vec3& a, const Vec3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
Vec3 operator*(double s, const Vec3& a)
{
  return { s * a[0], s * a[1], s * a[2] };
}
double dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vec3 normalized(const Vec3& a)
{
  const double n = std::sqrt(dot(a, a));
  return n > 0 ? (1.0 / n) * a : a;
}

// 5 x 7 block glyphs, row 0 at the top. Lowercase shapes chosen so that a, c and g share round
// parts: the paper's single-scale features confuse exactly these.
struct Glyph
{
  const char* rows[7];
};
const Glyph GlyphA = { { ".....", ".###.", "....#", ".####", "#...#", "#...#", ".####" } };
const Glyph GlyphC = { { ".....", ".....", ".####", "#....", "#....", "#....", ".####" } };
const Glyph GlyphG = { { ".####", "#...#", "#...#", ".####", "....#", "....#", ".###." } };
const Glyph GlyphH = { { "#....", "#....", "#.##.", "##..#", "#...#", "#...#", "#...#" } };

// A primitive owned by one class. Earlier primitives win where primitives overlap, which fixes
// the ground truth of overlapping structures (e.g. the trunk owns trunk/branch junctions).
struct Primitive
{
  enum Type
  {
    Capsule,
    Ball,
    Letter,
    Shell
  } type;
  int label;
  // Capsule: segment a-b, radius r. Ball: centre a, radius r. Shell: centre a, mid-radius r,
  // half-thickness cell.
  Vec3 a{}, b{};
  double r = 0.0;
  // Letter: corner `a` at the top-left of the glyph, columns along u, rows along v, extruded
  // along w over [w0, w1] from `a`; `cell` is the size of one glyph pixel.
  Vec3 u{}, v{}, w{};
  double cell = 0.0, w0 = 0.0, w1 = 0.0;
  const Glyph* glyph = nullptr;

  bool contains(const Vec3& p) const
  {
    switch (this->type)
    {
      case Capsule:
      {
        const Vec3 ab = this->b - this->a;
        const Vec3 ap = p - this->a;
        const double len2 = dot(ab, ab);
        double t = len2 > 0 ? dot(ap, ab) / len2 : 0.0;
        t = std::min(1.0, std::max(0.0, t));
        const Vec3 d = ap - t * ab;
        return dot(d, d) <= this->r * this->r;
      }
      case Ball:
      {
        const Vec3 d = p - this->a;
        return dot(d, d) <= this->r * this->r;
      }
      case Shell:
      {
        const Vec3 d = p - this->a;
        return std::fabs(std::sqrt(dot(d, d)) - this->r) <= this->cell;
      }
      case Letter:
      {
        const Vec3 d = p - this->a;
        const double cu = dot(d, this->u) / this->cell;
        const double cv = dot(d, this->v) / this->cell;
        const double cw = dot(d, this->w);
        if (cu < 0 || cu >= 5 || cv < 0 || cv >= 7 || cw < this->w0 || cw > this->w1)
        {
          return false;
        }
        return this->glyph->rows[static_cast<int>(cv)][static_cast<int>(cu)] == '#';
      }
    }
    return false;
  }

  void bounds(Vec3& lo, Vec3& hi) const
  {
    if (this->type == Letter)
    {
      lo = { 1e30, 1e30, 1e30 };
      hi = { -1e30, -1e30, -1e30 };
      for (int c = 0; c < 8; ++c)
      {
        const Vec3 corner = this->a + ((c & 1) ? 5 * this->cell : 0.0) * this->u +
          ((c & 2) ? 7 * this->cell : 0.0) * this->v + ((c & 4) ? this->w1 : this->w0) * this->w;
        for (int k = 0; k < 3; ++k)
        {
          lo[k] = std::min(lo[k], corner[k]);
          hi[k] = std::max(hi[k], corner[k]);
        }
      }
      return;
    }
    const Vec3& b2 = this->type == Capsule ? this->b : this->a;
    const double reach = this->r + (this->type == Shell ? this->cell : 0.0);
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(this->a[k], b2[k]) - reach;
      hi[k] = std::max(this->a[k], b2[k]) + reach;
    }
  }
};

Primitive capsule(int label, const Vec3& a, const Vec3& b, double r)
{
  Primitive p{ Primitive::Capsule, label };
  p.a = a;
  p.b = b;
  p.r = r;
  return p;
}

Primitive ball(int label, const Vec3& c, double r)
{
  Primitive p{ Primitive::Ball, label };
  p.a = c;
  p.r = r;
  return p;
}

Primitive shell(int label, const Vec3& c, double radius, double halfThickness)
{
  Primitive p{ Primitive::Shell, label };
  p.a = c;
  p.r = radius;
  p.cell = halfThickness;
  return p;
}

// A letter of height `height` centred at `centre`, its columns along u, rows along v and
// extruded over `depth` along w.
Primitive letter(int label, const Glyph& g, const Vec3& centre, const Vec3& u, const Vec3& v,
  const Vec3& w, double height, double depth)
{
  Primitive p{ Primitive::Letter, label };
  p.glyph = &g;
  p.u = u;
  p.v = v;
  p.w = w;
  p.cell = height / 7.0;
  p.a = centre - (2.5 * p.cell) * u - (3.5 * p.cell) * v;
  p.w0 = -0.5 * depth;
  p.w1 = 0.5 * depth;
  return p;
}

// Appends a smooth curve as a chain of capsules.
template <class Curve>
void appendTube(std::vector<Primitive>& out, int label, Curve curve, double radius, int segments)
{
  Vec3 prev = curve(0.0);
  for (int s = 1; s <= segments; ++s)
  {
    const Vec3 next = curve(static_cast<double>(s) / segments);
    out.push_back(capsule(label, prev, next, radius));
    prev = next;
  }
}

std::vector<Primitive> buildScene(SceneKind kind, std::uint64_t seed)
{
  std::vector<Primitive> prims;
  const Vec3 ex{ 1, 0, 0 }, ey{ 0, 1, 0 }, ez{ 0, 0, 1 };
  const Vec3 down{ 0, -1, 0 };
  switch (kind)
  {
    case SceneKind::NoisySpiral:
    {
      // A conical helix of 2.5 turns around the z axis.
      const double pi = 3.14159265358979323846;
      appendTube(
        prims, 2,
        [pi](double t) {
          const double angle = 2.0 * pi * 2.5 * t;
          const double radius = 0.12 + 0.24 * t;
          return Vec3{ 0.5 + radius * std::cos(angle), 0.5 + radius * std::sin(angle),
            0.15 + 0.7 * t };
        },
        0.045, 240);
      break;
    }
    case SceneKind::Alphabet:
    {
      const Glyph* glyphs[4] = { &GlyphA, &GlyphC, &GlyphG, &GlyphH };
      const Vec3 centres[4] = { { 0.27, 0.73, 0.5 }, { 0.73, 0.73, 0.5 }, { 0.27, 0.27, 0.5 },
        { 0.73, 0.27, 0.5 } };
      for (int n = 0; n < 4; ++n)
      {
        prims.push_back(letter(2 + n, *glyphs[n], centres[n], ex, down, ez, 0.38, 0.36));
      }
      break;
    }
    case SceneKind::OverlappingAlphabet:
    {
      // "a" faces the z axis, "g" faces the y axis; both centred, so their strokes cross.
      const Vec3 centre{ 0.5, 0.5, 0.5 };
      prims.push_back(letter(2, GlyphA, centre, ex, down, ez, 0.6, 0.3));
      prims.push_back(letter(3, GlyphG, centre + Vec3{ 0.04, 0.0, 0.0 }, ex, Vec3{ 0, 0, -1 }, ey,
        0.6, 0.3));
      break;
    }
    case SceneKind::Tubes:
    {
      const double pi = 3.14159265358979323846;
      auto trunk = [pi](double t) {
        return Vec3{ 0.5 + 0.08 * std::sin(pi * t), 0.1 + 0.8 * t, 0.5 + 0.05 * std::sin(2 * pi * t) };
      };
      appendTube(prims, 2, trunk, 0.085, 48);
      // Branches leave the trunk axis and curve away; their radius is a third of the trunk's.
      struct Branch
      {
        double at, azimuth, elevation, length, bend;
      };
      const Branch branches[] = { { 0.2, 0.3, 0.4, 0.30, 0.6 }, { 0.35, 2.4, -0.3, 0.28, -0.5 },
        { 0.5, 4.1, 0.2, 0.32, 0.4 }, { 0.65, 1.2, -0.5, 0.27, -0.7 },
        { 0.8, 3.3, 0.5, 0.25, 0.5 } };
      for (const Branch& br : branches)
      {
        const Vec3 start = trunk(br.at);
        const Vec3 dir = normalized(Vec3{ std::cos(br.azimuth) * std::cos(br.elevation),
          0.35 * std::sin(br.elevation), std::sin(br.azimuth) * std::cos(br.elevation) });
        const Vec3 side = normalized(Vec3{ -dir[2], 0.6, dir[0] });
        appendTube(
          prims, 3,
          [=](double t) {
            const double s = br.length * t;
            return start + s * dir + (br.bend * s * s) * side;
          },
          0.028, 24);
      }
      break;
    }
    case SceneKind::BallsAndRods:
    {
      // Rejection sampling of non-touching shapes from the scene's own random stream.
      Rng rng(seed, 0x5CE4E5);
      struct Placed
      {
        Vec3 a, b;
        double r;
      };
      std::vector<Placed> placed;
      auto distanceSegments = [](const Placed& p, const Placed& q) {
        // conservative: distance between sample points along both segments
        double best = 1e30;
        for (int i = 0; i <= 8; ++i)
        {
          for (int j = 0; j <= 8; ++j)
          {
            const Vec3 x = p.a + (i / 8.0) * (p.b - p.a);
            const Vec3 y = q.a + (j / 8.0) * (q.b - q.a);
            const Vec3 d = x - y;
            best = std::min(best, std::sqrt(dot(d, d)));
          }
        }
        return best;
      };
      auto tryPlace = [&](bool isRod) {
        for (int attempt = 0; attempt < 500; ++attempt)
        {
          Placed c;
          const double margin = isRod ? 0.2 : 0.12;
          const Vec3 centre{ margin + (1 - 2 * margin) * rng.uniform(),
            margin + (1 - 2 * margin) * rng.uniform(), margin + (1 - 2 * margin) * rng.uniform() };
          if (isRod)
          {
            const double z = 2 * rng.uniform() - 1;
            const double phi = 6.283185307179586 * rng.uniform();
            const double s = std::sqrt(1 - z * z);
            const Vec3 dir{ s * std::cos(phi), s * std::sin(phi), z };
            c = { centre - 0.13 * dir, centre + 0.13 * dir, 0.028 };
          }
          else
          {
            c = { centre, centre, 0.075 };
          }
          bool clear = true;
          for (const Placed& q : placed)
          {
            if (distanceSegments(c, q) < c.r + q.r + 0.05)
            {
              clear = false;
              break;
            }
          }
          if (clear)
          {
            placed.push_back(c);
            return c;
          }
        }
        return Placed{ {}, {}, 0.0 };
      };
      for (int n = 0; n < 6; ++n)
      {
        const Placed c = tryPlace(false);
        if (c.r > 0)
        {
          prims.push_back(ball(2, c.a, c.r));
        }
      }
      for (int n = 0; n < 8; ++n)
      {
        const Placed c = tryPlace(true);
        if (c.r > 0)
        {
          prims.push_back(capsule(3, c.a, c.b, c.r));
        }
      }
      break;
    }
    case SceneKind::Textures:
    {
      // Three overlapping-free blobs; what fills them (and the background) is the texture.
      prims.push_back(ball(2, { 0.32, 0.30, 0.36 }, 0.19));
      prims.push_back(ball(3, { 0.70, 0.38, 0.62 }, 0.19));
      prims.push_back(ball(4, { 0.45, 0.74, 0.50 }, 0.19));
      break;
    }
    case SceneKind::Shells:
    {
      // Mid-radii and half-thicknesses in units of the cube; thin shells are about two voxels
      // thick at 64^3, thick ones five.
      const Vec3 centre{ 0.5, 0.52, 0.48 };
      const double radii[4] = { 0.12, 0.2, 0.28, 0.38 };
      for (int n = 0; n < 4; ++n)
      {
        const bool thin = n % 2 == 0;
        prims.push_back(shell(thin ? 2 : 3, centre, radii[n], thin ? 0.016 : 0.04));
      }
      break;
    }
    case SceneKind::Helix:
    {
      // The helix comes first, so it owns the voxels where it touches the tube.
      const double pi = 3.14159265358979323846;
      appendTube(
        prims, 2,
        [pi](double t) {
          const double angle = 2.0 * pi * 3.0 * t;
          return Vec3{ 0.5 + 0.25 * std::cos(angle), 0.5 + 0.25 * std::sin(angle), 0.1 + 0.8 * t };
        },
        0.02, 300);
      prims.push_back(capsule(3, { 0.5, 0.5, 0.08 }, { 0.5, 0.5, 0.92 }, 0.09));
      break;
    }
  }
  return prims;
}

// The Textures scene's fill: per class a zero-mean, unit-variance pattern, as sums of plane waves
// (so any voxel is computed on its own). Background: waves of a 12-voxel wavelength (at 64^3)
// along one direction; "fine" and "coarse": eight waves of random directions and phases with
// wavelengths of 3 and 9 voxels (isotropic); "stripes": one wave of 6 voxels along another axis.
class TextureField
{
public:
  explicit TextureField(std::uint64_t seed)
  {
    Rng rng(seed, 0x7E47u);
    auto direction = [&rng]() {
      const double z = 2 * rng.uniform() - 1;
      const double phi = 6.283185307179586 * rng.uniform();
      const double s = std::sqrt(1 - z * z);
      return Vec3{ s * std::cos(phi), s * std::sin(phi), z };
    };
    const double twoPi = 6.283185307179586;
    this->Waves[1].push_back({ (twoPi * 64.0 / 12.0) * normalized(Vec3{ 0.0, 1.0, 1.0 }), twoPi * rng.uniform() });
    for (int w = 0; w < 8; ++w)
    {
      this->Waves[2].push_back({ (twoPi * 64.0 / 3.0) * direction(), twoPi * rng.uniform() });
      this->Waves[3].push_back({ (twoPi * 64.0 / 9.0) * direction(), twoPi * rng.uniform() });
    }
    this->Waves[4].push_back({ (twoPi * 64.0 / 6.0) * Vec3{ 1.0, 0.0, 0.0 }, twoPi * rng.uniform() });
  }

  // In [-sqrt(2), sqrt(2)] for one wave; unit variance over the region in every case.
  double value(int label, const Vec3& p) const
  {
    const auto& waves = this->Waves[std::min(std::max(label, 1), 4)];
    double v = 0.0;
    for (const Wave& w : waves)
    {
      v += std::cos(dot(w.k, p) + w.phase);
    }
    return v * std::sqrt(2.0 / static_cast<double>(waves.size()));
  }

private:
  struct Wave
  {
    Vec3 k;
    double phase;
  };
  std::vector<Wave> Waves[5];
};

// A uniform grid of buckets over the unit cube, so a point is tested against the few primitives
// near it rather than all of them (the spiral alone has 240 capsules).
class PrimitiveIndex
{
public:
  explicit PrimitiveIndex(const std::vector<Primitive>& prims)
    : Prims(prims)
    , Buckets(static_cast<std::size_t>(N) * N * N)
  {
    for (std::size_t p = 0; p < prims.size(); ++p)
    {
      Vec3 lo, hi;
      prims[p].bounds(lo, hi);
      int b0[3], b1[3];
      for (int k = 0; k < 3; ++k)
      {
        b0[k] = std::max(0, std::min(N - 1, static_cast<int>(std::floor(lo[k] * N))));
        b1[k] = std::max(0, std::min(N - 1, static_cast<int>(std::floor(hi[k] * N))));
      }
      for (int z = b0[2]; z <= b1[2]; ++z)
        for (int y = b0[1]; y <= b1[1]; ++y)
          for (int x = b0[0]; x <= b1[0]; ++x)
            this->Buckets[(static_cast<std::size_t>(z) * N + y) * N + x].push_back(static_cast<int>(p));
    }
  }

  // The class at p: the first primitive (in scene order) containing it, else background (1).
  int label(const Vec3& p) const
  {
    int b[3];
    for (int k = 0; k < 3; ++k)
    {
      b[k] = std::max(0, std::min(N - 1, static_cast<int>(std::floor(p[k] * N))));
    }
    for (int idx : this->Buckets[(static_cast<std::size_t>(b[2]) * N + b[1]) * N + b[0]])
    {
      if (this->Prims[idx].contains(p))
      {
        return this->Prims[idx].label;
      }
    }
    return 1;
  }

private:
  static constexpr int N = 24;
  const std::vector<Primitive>& Prims;
  std::vector<std::vector<int>> Buckets; // primitive indices in scene order
};

} // namespace

const char* sceneName(SceneKind kind)
{
  switch (kind)
  {
    case SceneKind::NoisySpiral:
      return "NoisySpiral";
    case SceneKind::Alphabet:
      return "Alphabet";
    case SceneKind::OverlappingAlphabet:
      return "OverlappingAlphabet";
    case SceneKind::Tubes:
      return "Tubes";
    case SceneKind::BallsAndRods:
      return "BallsAndRods";
    case SceneKind::Textures:
      return "Textures";
    case SceneKind::Shells:
      return "Shells";
    case SceneKind::Helix:
      return "Helix";
  }
  return "unknown";
}

SceneKind sceneFromName(const std::string& name)
{
  for (int k = 0; k < NumberOfScenes; ++k)
  {
    if (name == sceneName(static_cast<SceneKind>(k)))
    {
      return static_cast<SceneKind>(k);
    }
  }
  std::ostringstream msg;
  msg << "Unknown scene '" << name << "'. Known scenes:";
  for (int k = 0; k < NumberOfScenes; ++k)
  {
    msg << ' ' << sceneName(static_cast<SceneKind>(k));
  }
  throw InputError(msg.str());
}

std::vector<std::string> classNames(SceneKind kind)
{
  switch (kind)
  {
    case SceneKind::NoisySpiral:
      return { "background", "spiral" };
    case SceneKind::Alphabet:
      return { "background", "a", "c", "g", "h" };
    case SceneKind::OverlappingAlphabet:
      return { "background", "a", "g" };
    case SceneKind::Tubes:
      return { "background", "trunk", "branches" };
    case SceneKind::BallsAndRods:
      return { "background", "balls", "rods" };
    case SceneKind::Textures:
      return { "background", "fine", "coarse", "stripes" };
    case SceneKind::Shells:
      return { "background", "thin", "thick" };
    case SceneKind::Helix:
      return { "background", "helix", "tube" };
  }
  return { "background" };
}

void generateScene(const SceneParameters& p, const Extent& piece, float* intensity, int* labels)
{
  if (static_cast<int>(p.kind) < 0 || static_cast<int>(p.kind) >= NumberOfScenes)
  {
    throw InputError("Unknown scene number " + std::to_string(static_cast<int>(p.kind)) + ".");
  }
  for (int d : p.dims)
  {
    if (d < 1 || d > 4096)
    {
      throw InputError("Scene dimensions must be between 1 and 4096 voxels per axis.");
    }
  }
  if (!(p.noise >= 0.0) || !std::isfinite(p.noise))
  {
    throw InputError("The noise level must be a finite number >= 0.");
  }
  const Extent whole = Extent::fromDimensions(p.dims[0], p.dims[1], p.dims[2]);
  if (piece.empty() || !whole.contains(piece))
  {
    throw InputError("The requested piece lies outside the scene's grid.");
  }
  if (!intensity || !labels)
  {
    throw InputError("generateScene needs output arrays.");
  }

  const std::vector<Primitive> prims = buildScene(p.kind, p.seed);
  const PrimitiveIndex index(prims);
  const bool textured = p.kind == SceneKind::Textures;
  const TextureField texture(p.seed);
  // intensity of a point of class `label`: 0/1 shapes, or the class's texture around 0.5
  auto fill = [&](int label, const Vec3& q) {
    if (textured)
    {
      return 0.5 + 0.25 * texture.value(label, q);
    }
    return label == 1 ? 0.0 : 1.0;
  };
  const int n = std::max(p.dims[0], std::max(p.dims[1], p.dims[2]));
  const double h = 1.0 / n;
  // Unit-cube coordinate of voxel centre i on an axis of d voxels: the grid is centred in the cube.
  double offset[3];
  for (int k = 0; k < 3; ++k)
  {
    offset[k] = 0.5 - 0.5 * p.dims[k] * h;
  }
  const std::uint64_t noiseSeed = splitmix64(p.seed ^ 0xA0761D6478BD642Full);
  const int nx = piece.dim(0), ny = piece.dim(1), nz = piece.dim(2);

#pragma omp parallel for schedule(dynamic, 1)
  for (int kk = 0; kk < nz; ++kk)
  {
    const int k = piece.lo(2) + kk;
    for (int jj = 0; jj < ny; ++jj)
    {
      const int j = piece.lo(1) + jj;
      for (int ii = 0; ii < nx; ++ii)
      {
        const int i = piece.lo(0) + ii;
        const Vec3 c{ offset[0] + (i + 0.5) * h, offset[1] + (j + 0.5) * h, offset[2] + (k + 0.5) * h };
        const int centreLabel = index.label(c);
        // Partial volume: if the eight half-way points agree with the centre the voxel is pure;
        // otherwise it straddles a boundary and is supersampled 4 x 4 x 4.
        bool pure = true;
        for (int q = 0; q < 8 && pure; ++q)
        {
          const Vec3 s{ c[0] + ((q & 1) ? 0.25 : -0.25) * h, c[1] + ((q & 2) ? 0.25 : -0.25) * h,
            c[2] + ((q & 4) ? 0.25 : -0.25) * h };
          pure = index.label(s) == centreLabel;
        }
        double value = fill(centreLabel, c);
        if (!pure)
        {
          double sum = 0.0;
          for (int q = 0; q < 64; ++q)
          {
            const Vec3 s{ c[0] + ((q & 3) - 1.5) * 0.25 * h, c[1] + (((q >> 2) & 3) - 1.5) * 0.25 * h,
              c[2] + (((q >> 4) & 3) - 1.5) * 0.25 * h };
            sum += fill(index.label(s), s);
          }
          value = sum / 64.0;
        }
        const std::uint64_t g =
          (static_cast<std::uint64_t>(k) * p.dims[1] + static_cast<std::uint64_t>(j)) * p.dims[0] +
          static_cast<std::uint64_t>(i);
        if (p.noise > 0.0)
        {
          value += p.noise * hashNormal(noiseSeed, g);
        }
        const std::size_t o = piece.index(i, j, k);
        intensity[o] = static_cast<float>(value);
        labels[o] = centreLabel;
      }
    }
  }
}

} // namespace scenes
} // namespace sparsevr
