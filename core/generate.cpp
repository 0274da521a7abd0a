// generate.cpp — the drops benchmark scene and random test scenes (see generate.h).
// Values are rounded to decimal steps (1e-4 world units at extent 1) so that the JSON they
// print reads well; rotations are random unit quaternions made without trigonometry.
#include "generate.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "check.h"

namespace bl {

namespace {

// splitmix64 (Steele, Lea, Flood 2014): tiny, full period, well mixed; our own mapping to
// doubles so nothing depends on a standard library's distributions.
class Rng {
 public:
  explicit Rng(uint64_t seed) : m_state(seed) {}
  uint64_t next() {
    uint64_t z = (m_state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double unit() { return double(next() >> 11) * 0x1.0p-53; }  // [0, 1), 53 random bits
  double uniform(double a, double b) { return a + (b - a) * unit(); }
  uint32_t below(uint32_t n) { return uint32_t(((next() >> 32) * uint64_t(n)) >> 32); }
  bool chance(double p) { return unit() < p; }
  // Roughly normal, mean 0, standard deviation 1 (Irwin-Hall, 4 uniforms), |x| <= 3.46.
  double bell() { return (unit() + unit() + unit() + unit() - 2.0) * 1.7320508075688772; }

 private:
  uint64_t m_state;
};

// Rounds to a multiple of 1 / perUnit. Dividing the integer by perUnit (rather than
// multiplying by the step) gives the double nearest the decimal, which prints shortest.
double roundTo(double x, double perUnit) {
  return std::round(x * perUnit) / perUnit;
}
// The same for a length that must stay > 0: at least one step.
double roundLength(double x, double perUnit) {
  return std::max(std::round(x * perUnit), 1.0) / perUnit;
}

dquat normalized(double x, double y, double z, double w) {
  double n = std::sqrt(x * x + y * y + z * z + w * w);
  return {x / n, y / n, z / n, w / n};
}

// Uniformly distributed rotation: a point drawn uniformly in the unit 4-ball (by rejection),
// projected onto the sphere.
dquat randomRotation(Rng& rng) {
  for (;;) {
    double x = rng.uniform(-1, 1), y = rng.uniform(-1, 1), z = rng.uniform(-1, 1),
           w = rng.uniform(-1, 1);
    double n2 = x * x + y * y + z * z + w * w;
    if (n2 <= 1 && n2 >= 1e-4) return normalized(x, y, z, w);
  }
}

// A rotation of at most about `tilt` radians from the identity (small-angle quaternion).
dquat smallRotation(Rng& rng, double tilt) {
  double h = 0.5 * tilt;
  return normalized(rng.uniform(-h, h), rng.uniform(-h, h), rng.uniform(-h, h), 1.0);
}

// A colour channel rounded to 0.01 (finer than the GPU's 8 bits would show; prints short).
float channel(double c) {
  return float(std::round(std::clamp(c, 0.0, 1.0) * 100.0) / 100.0);
}

// ---- drops -------------------------------------------------------------------------------

// The drops scene in design units: x, z in [-2, 2], drops at y in [0, 1.5] above the pool's
// top face at y = 0, radii 0.03..0.15, blend radii 0.05..0.2. Every length is then multiplied
// by kDropsScale = 1.7, chosen so that voxel sizes 0.05 .. 0.007 give about 4K .. 360K leaf
// bricks, the range of the seed's sweep (the table is in docs/FORMATS.md). At scale 1 the
// region is too small for 4K bricks of 0.35 units at voxel size 0.05.
constexpr double kDropsScale = 1.7;
constexpr double kHalfX = 2.0, kHalfZ = 2.0, kHeight = 1.5;
constexpr double kRadiusMin = 0.03, kRadiusMax = 0.15;
constexpr double kBlendMin = 0.05, kBlendMax = 0.2;
constexpr double kClustersPerSqrtDrop = 3.0;  // clusters = 3 sqrt(drops): 95 for 1023 drops
constexpr double kSpread = 0.4;               // cluster spread (standard deviation per axis)
constexpr double kPerUnit = 1e4;              // value grid of the drops scene: 1e-4 world units

}  // namespace

Scene dropsScene(const DropsOptions& o) {
  BL_CHECK(o.edits >= 1 && o.edits <= kMaxEdits);
  constexpr double k = kDropsScale;
  auto len = [&](double x) { return roundLength(x * k, kPerUnit); };
  auto at = [&](double x) { return roundTo(x * k, kPerUnit); };
  Rng rng(o.seed);
  Scene s;
  s.voxelSize = o.voxelSize;
  s.camera = Camera{.eye = {0, at(3.2), at(6.4)}, .target = {0, at(0.45), 0}, .fovDegrees = 45};

  // The pool: a flattened rounded box whose top face is y = 0.
  Edit pool;
  pool.shape = Shape::Box;
  pool.params = {len(kHalfX + 0.2), len(0.15), len(kHalfZ + 0.2), len(0.1)};
  pool.position = {0, at(-0.15), 0};
  pool.color = {channel(0.10), channel(0.30), channel(0.55)};
  s.edits.push_back(pool);

  // Drops gather in clusters (splashes and falling streams) so that many overlap and chain
  // their smooth blends. The cluster count grows slowly with the edit count.
  uint32_t drops = o.edits - 1;
  uint32_t clusters = std::max(1u, uint32_t(std::sqrt(double(drops)) * kClustersPerSqrtDrop));
  std::vector<dvec3> centres(clusters);
  for (auto& c : centres)
    c = {rng.uniform(-kHalfX + 0.3, kHalfX - 0.3), rng.uniform(0.0, kHeight - 0.2),
         rng.uniform(-kHalfZ + 0.3, kHalfZ - 0.3)};

  for (uint32_t i = 0; i < drops; ++i) {
    const dvec3& c = centres[rng.below(clusters)];
    Edit e;
    double r = rng.uniform(kRadiusMin, kRadiusMax);
    // Drops stay inside the region (those pushed below y = 0 merge into the pool).
    double x = std::clamp(c[0] + kSpread * rng.bell(), -kHalfX, kHalfX);
    double y = std::clamp(c[1] + kSpread * rng.bell(), -0.05, kHeight);
    double z = std::clamp(c[2] + kSpread * rng.bell(), -kHalfZ, kHalfZ);
    e.position = {at(x), at(y), at(z)};
    if (rng.chance(0.15)) {  // a falling drop: a slightly tilted vertical capsule
      e.shape = Shape::Capsule;
      e.params = {len(r * rng.uniform(0.5, 1.5)), len(r * 0.8), 0, 0};
      e.rotation = smallRotation(rng, 0.4);
    } else {
      e.shape = Shape::Sphere;
      e.params = {len(r), 0, 0, 0};
    }
    if (rng.chance(0.04)) {  // a dimple carved out of whatever it touches
      e.op = Op::Subtract;
      e.params[e.shape == Shape::Sphere ? 0 : 1] = len(r * 0.6);
      e.blend = len(rng.uniform(kBlendMin, 0.5 * (kBlendMin + kBlendMax)));
    } else {
      e.op = Op::Union;
      e.blend = len(rng.uniform(kBlendMin, kBlendMax));
    }
    double t = rng.unit();
    e.color = {channel(0.15 + 0.25 * t), channel(0.45 + 0.35 * t), channel(0.75 + 0.2 * t)};
    s.edits.push_back(e);
  }
  // Drops in order along x (stable, so ties keep their generation order on every platform):
  // the edits near any brick are then mostly contiguous in the list, as a sculpting tool would
  // write them, which keeps the backward culling walk from widening its thresholds on edits
  // that come after them.
  std::stable_sort(s.edits.begin() + 1, s.edits.end(),
                   [](const Edit& a, const Edit& b) { return a.position[0] < b.position[0]; });
  return s;
}

Scene randomScene(uint64_t seed, const RandomSceneOptions& o) {
  BL_CHECK(o.extent >= 1e-2 && o.extent <= 1e6);
  uint32_t minEdits = std::clamp(o.minEdits, 1u, kMaxEdits);
  uint32_t maxEdits = std::clamp(o.maxEdits, minEdits, kMaxEdits);
  Rng rng(seed);
  Scene s;
  s.voxelSize = o.voxelSize;
  const double ext = o.extent;
  const double perUnit = 1e4 / ext;  // values on a 1e-4 x extent grid
  auto len = [&](double x) { return roundLength(x, perUnit); };

  uint32_t count = minEdits + rng.below(maxEdits - minEdits + 1);
  dvec3 prevPos{0, 0, 0};
  double prevSize = 0;
  for (uint32_t i = 0; i < count; ++i) {
    Edit e;
    e.shape = Shape(rng.below(kShapeCount));
    if (i == 0) {
      e.op = Op::Union;
    } else {
      double u = rng.unit();
      e.op = u < 0.6 ? Op::Union : u < 0.88 ? Op::Subtract : Op::Intersect;
    }
    double size = rng.uniform(0.1, 0.6) * ext;  // world-space size of the shape
    if (e.op == Op::Intersect) size *= 2;       // so that an intersect keeps something
    e.scale = rng.chance(0.6) ? 1.0 : roundTo(rng.uniform(0.5, 2.0), 100);
    double sl = size / e.scale;  // size in the local frame
    auto& a = e.params;
    switch (e.shape) {
      case Shape::Sphere:
        a = {len(sl), 0, 0, 0};
        break;
      case Shape::Box:
        a = {len(sl * rng.uniform(0.4, 1)), len(sl * rng.uniform(0.4, 1)),
             len(sl * rng.uniform(0.4, 1)), 0};
        if (rng.chance(0.5))
          a[3] = roundTo(std::min({a[0], a[1], a[2]}) * rng.uniform(0, 0.5), perUnit);
        break;
      case Shape::Torus: {
        double major = len(sl * rng.uniform(0.5, 0.8));
        a = {major, len(major * rng.uniform(0.15, 0.5)), 0, 0};
        break;
      }
      case Shape::Capsule:
        a = {roundTo(sl * rng.uniform(0, 0.7), perUnit), len(sl * rng.uniform(0.2, 0.5)), 0, 0};
        break;
      case Shape::Cylinder:
        a = {len(sl * rng.uniform(0.3, 1)), len(sl * rng.uniform(0.3, 1)), 0, 0};
        break;
      case Shape::Cone:
        a = {len(sl * rng.uniform(0.4, 1)), len(sl * rng.uniform(0.2, 0.8)),
             rng.chance(0.5) ? 0.0 : roundTo(sl * rng.uniform(0, 0.5), perUnit), 0};
        break;
      case Shape::Octahedron:
        a = {len(sl), 0, 0, 0};
        break;
      case Shape::BoxFrame:
        a = {len(sl * rng.uniform(0.5, 1)), len(sl * rng.uniform(0.5, 1)),
             len(sl * rng.uniform(0.5, 1)), 0};
        a[3] = len(std::min({a[0], a[1], a[2]}) * rng.uniform(0.05, 0.2));
        break;
    }
    if (i > 0 && rng.chance(0.5)) {
      // Next to the previous edit, overlapping it, so that smooth blends chain.
      dquat d = randomRotation(rng);  // its vector part is a random direction (unnormalized)
      double dn = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      double dist = (prevSize + size) * rng.uniform(0.2, 0.6);
      for (int k = 0; k < 3; ++k) {
        double v = dn > 1e-3 ? d[k] / dn : (k == 0 ? 1.0 : 0.0);
        e.position[k] = roundTo(std::clamp(prevPos[k] + v * dist, -ext, ext), perUnit);
      }
    } else {
      for (auto& p : e.position) p = roundTo(rng.uniform(-ext, ext), perUnit);
    }
    if (rng.chance(0.7)) e.rotation = randomRotation(rng);
    if (!rng.chance(0.4)) e.blend = len(rng.uniform(0.02, 0.3) * ext);
    e.color = {channel(rng.unit()), channel(rng.unit()), channel(rng.unit())};
    prevPos = e.position;
    prevSize = size;
    s.edits.push_back(e);
  }
  return s;
}

}  // namespace bl
