// Shapes against analytic distances (computed independently in double precision), the
// 1-Lipschitz property, and containment in the local bounding box that culling relies on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/gpu_types.h"
#include "core/shapes.h"

using namespace bl;

namespace {

struct D3 {
  double x, y, z;
};
double len(double x, double y) { return std::sqrt(x * x + y * y); }
double len(D3 a) { return std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z); }

// Signed distance to an axis-aligned box of half extents b (exact).
double boxDistance(D3 p, D3 b) {
  D3 q{std::fabs(p.x) - b.x, std::fabs(p.y) - b.y, std::fabs(p.z) - b.z};
  D3 o{std::max(q.x, 0.0), std::max(q.y, 0.0), std::max(q.z, 0.0)};
  return len(o) + std::min(std::max(q.x, std::max(q.y, q.z)), 0.0);
}

// Distance from 2D point to segment.
double segDist(double px, double py, double ax, double ay, double bx, double by) {
  double dx = bx - ax, dy = by - ay;
  double t = std::clamp(((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return len(px - ax - t * dx, py - ay - t * dy);
}

// Signed distance to a convex polygon (counter-clockwise vertices) in 2D.
double polygonDistance(double px, double py, const std::vector<std::array<double, 2>>& v) {
  double d = 1e300;
  bool inside = true;
  for (size_t i = 0; i < v.size(); ++i) {
    auto a = v[i], b = v[(i + 1) % v.size()];
    d = std::min(d, segDist(px, py, a[0], a[1], b[0], b[1]));
    double cross = (b[0] - a[0]) * (py - a[1]) - (b[1] - a[1]) * (px - a[0]);
    if (cross < 0) inside = false;
  }
  return inside ? -d : d;
}

// Reference distances (double) for each shape, from the scene-file parameters.
double referenceDistance(const Edit& e, D3 p) {
  const auto& a = e.params;
  switch (e.shape) {
    case Shape::Sphere: return len(p) - a[0];
    case Shape::Box: {
      D3 inner{a[0] - a[3], a[1] - a[3], a[2] - a[3]};
      return boxDistance(p, inner) - a[3];
    }
    case Shape::Torus: return len(len(p.x, p.z) - a[0], p.y) - a[1];
    case Shape::Capsule: {
      double y = p.y - std::clamp(p.y, -a[0], a[0]);
      return len(D3{p.x, y, p.z}) - a[1];
    }
    case Shape::Cylinder:
      return polygonDistance(len(p.x, p.z), p.y, {{-a[1], -a[0]}, {a[1], -a[0]}, {a[1], a[0]}, {-a[1], a[0]}});
    case Shape::Cone: {
      double h = a[0], r1 = a[1], r2 = a[2];
      // The solid of revolution's profile, mirrored to a symmetric convex trapezoid.
      return polygonDistance(len(p.x, p.z), p.y, {{-r1, -h}, {r1, -h}, {r2, h}, {-r2, h}});
    }
    case Shape::Octahedron: {
      // Exact distance to the convex polytope |x|+|y|+|z| <= s: project onto the face plane,
      // then clamp to the triangle by checking its edges.
      double s = a[0];
      D3 q{std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)};
      double m = (q.x + q.y + q.z - s);
      if (m <= 0) {
        // Inside: distance to the nearest face plane (all faces are equally oriented).
        return m / std::sqrt(3.0);
      }
      // Outside: minimum distance to the face triangle (s,0,0),(0,s,0),(0,0,s) in the octant.
      auto segment3 = [](D3 p, D3 a, D3 b) {
        D3 d{b.x - a.x, b.y - a.y, b.z - a.z};
        double t = std::clamp(((p.x - a.x) * d.x + (p.y - a.y) * d.y + (p.z - a.z) * d.z) /
                                  (d.x * d.x + d.y * d.y + d.z * d.z), 0.0, 1.0);
        return len(D3{p.x - a.x - t * d.x, p.y - a.y - t * d.y, p.z - a.z - t * d.z});
      };
      D3 pr{q.x - m / 3, q.y - m / 3, q.z - m / 3};  // projection onto the plane
      if (pr.x >= 0 && pr.y >= 0 && pr.z >= 0) return m / std::sqrt(3.0);
      D3 A{s, 0, 0}, B{0, s, 0}, C{0, 0, s};
      return std::min({segment3(q, A, B), segment3(q, B, C), segment3(q, C, A)});
    }
    case Shape::BoxFrame: {
      // Union of the 12 bars, valid for points outside the frame (the only points tested).
      double bx = a[0], by = a[1], bz = a[2], t = a[3];
      double d = 1e300;
      for (int sx = -1; sx <= 1; sx += 2)
        for (int sy = -1; sy <= 1; sy += 2) {
          d = std::min(d, boxDistance({p.x - sx * (bx - t), p.y - sy * (by - t), p.z}, {t, t, bz}));
          d = std::min(d, boxDistance({p.x - sx * (bx - t), p.y, p.z - sy * (bz - t)}, {t, by, t}));
          d = std::min(d, boxDistance({p.x, p.y - sx * (by - t), p.z - sy * (bz - t)}, {bx, t, t}));
        }
      return d;
    }
  }
  return 0;
}

Edit makeShape(Shape s) {
  Edit e;
  e.shape = s;
  switch (s) {
    case Shape::Sphere: e.params = {0.7, 0, 0, 0}; break;
    case Shape::Box: e.params = {0.6, 0.4, 0.8, 0.1}; break;
    case Shape::Torus: e.params = {0.6, 0.2, 0, 0}; break;
    case Shape::Capsule: e.params = {0.5, 0.25, 0, 0}; break;
    case Shape::Cylinder: e.params = {0.5, 0.35, 0, 0}; break;
    case Shape::Cone: e.params = {0.5, 0.6, 0.2, 0}; break;
    case Shape::Octahedron: e.params = {0.8, 0, 0, 0}; break;
    case Shape::BoxFrame: e.params = {0.6, 0.5, 0.7, 0.08}; break;
  }
  return e;
}

float gpuDistance(const glsl::Edit& g, D3 p) {
  return glsl::editDistance(g, glsl::vec3(float(p.x), float(p.y), float(p.z)));
}

}  // namespace

class ShapeTest : public ::testing::TestWithParam<int> {};

TEST_P(ShapeTest, MatchesAnalyticDistance) {
  Edit e = makeShape(Shape(GetParam()));
  glsl::Edit g = toGpuEdit(e, {0, 0, 0});
  std::mt19937 rng(1234 + GetParam());
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  int checked = 0;
  for (int i = 0; i < 20000; ++i) {
    D3 p{u(rng), u(rng), u(rng)};
    double ref = referenceDistance(e, p);
    if (e.shape == Shape::BoxFrame && ref < 0.02) continue;  // reference valid outside only
    float d = gpuDistance(g, p);
    ASSERT_NEAR(d, ref, 2e-5) << shapeName(e.shape) << " at " << p.x << "," << p.y << "," << p.z;
    ++checked;
  }
  EXPECT_GT(checked, 10000);
}

TEST_P(ShapeTest, IsOneLipschitzAndInsideItsBox) {
  Edit e = makeShape(Shape(GetParam()));
  e.scale = 1.7;
  e.rotation = quatFromEulerDegrees(20, 35, -50);
  e.position = {0.3, -0.2, 0.1};
  glsl::Edit g = toGpuEdit(e, {0, 0, 0});
  Aabb box = editWorldBounds(e, 0.0);
  std::mt19937 rng(99 + GetParam());
  std::uniform_real_distribution<double> u(-3.0, 3.0), small(-0.05, 0.05);
  for (int i = 0; i < 20000; ++i) {
    D3 p{u(rng), u(rng), u(rng)};
    D3 q{p.x + small(rng), p.y + small(rng), p.z + small(rng)};
    double dp = gpuDistance(g, p), dq = gpuDistance(g, q);
    double dist = len(D3{p.x - q.x, p.y - q.y, p.z - q.z});
    ASSERT_LE(std::fabs(dp - dq), dist * (1 + 1e-4) + 1e-5) << shapeName(e.shape);
    // Outside the world box, the distance is at least the distance to the box.
    double bx = std::max({box.lo[0] - p.x, p.x - box.hi[0], 0.0});
    double by = std::max({box.lo[1] - p.y, p.y - box.hi[1], 0.0});
    double bz = std::max({box.lo[2] - p.z, p.z - box.hi[2], 0.0});
    double outside = len(D3{bx, by, bz});
    if (outside > 0) {
      ASSERT_GE(dp, outside - 1e-5) << shapeName(e.shape);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllShapes, ShapeTest, ::testing::Range(0, int(kShapeCount)),
                         [](const auto& info) { return std::string(shapeName(Shape(info.param))); });

TEST(Ops, SmoothMinIsExactlyMinOutsideTheBlend) {
  // Culling relies on smin(a, b) == min(a, b) bit for bit when |a - b| >= r.
  float r = 0.1f, inv = 0.25f / 0.1f;
  EXPECT_EQ(glsl::sminQuadratic(1.0f, 1.2f, r, inv), 1.0f);
  EXPECT_EQ(glsl::smaxQuadratic(1.0f, 1.2f, r, inv), 1.2f);
  EXPECT_LT(glsl::sminQuadratic(1.0f, 1.05f, r, inv), 1.0f);
  EXPECT_GT(glsl::smaxQuadratic(1.0f, 1.05f, r, inv), 1.05f);
  // Smooth min of equal values pulls down by r/4.
  EXPECT_NEAR(glsl::sminQuadratic(0.5f, 0.5f, r, inv), 0.5f - 0.025f, 1e-7);
}

TEST(Ops, CombineFollowsTheDocumentedFormulas) {
  using glsl::combineEdit;
  const float sat = 2.0f;
  EXPECT_EQ(combineEdit(1.0f, 0.5f, BL_OP_UNION, 0, 0, sat), 0.5f);
  EXPECT_EQ(combineEdit(1.0f, 0.5f, BL_OP_SUBTRACT, 0, 0, sat), 1.0f);
  EXPECT_EQ(combineEdit(-1.0f, 0.5f, BL_OP_SUBTRACT, 0, 0, sat), -0.5f);
  EXPECT_EQ(combineEdit(-1.0f, 0.5f, BL_OP_INTERSECT, 0, 0, sat), 0.5f);
  EXPECT_EQ(combineEdit(sat, 0.25f, BL_OP_UNION, 0.1f, 2.5f, sat), 0.25f);
  EXPECT_EQ(combineEdit(sat, 0.25f, BL_OP_INTERSECT, 0.1f, 2.5f, sat), sat);
  // Saturation: results are clamped to [-sat, sat].
  EXPECT_EQ(combineEdit(sat, -7.0f, BL_OP_UNION, 0, 0, sat), -sat);
  EXPECT_EQ(combineEdit(1.0f, -7.0f, BL_OP_SUBTRACT, 0, 0, sat), sat);
}

TEST(Cull, DroppedAndRestartEditsAreExactOnTheirBounds) {
  // pruneEdit's facts, checked on every (running value, distance) pair of the ranges it was
  // given: a dropped edit returns the running value bit for bit; after a restart the result
  // is the same as from +sat (what the culled list starts from).
  const float sat = 0.5f, r = 0.2f, inv = 0.25f / 0.2f, m = 1e-4f, rho = 0.03f;
  uint32_t drops = 0, restarts = 0;
  for (uint32_t op : {BL_OP_UNION, BL_OP_SUBTRACT, BL_OP_INTERSECT})
    for (float blend : {0.0f, r})
      for (int gi = -10; gi <= 10; ++gi)
        for (int di = -40; di <= 40; ++di) {
          float g = sat * float(gi) / 10.0f, dc = 2.0f * sat * float(di) / 40.0f;
          glsl::vec2 f = gi == 0 ? glsl::unknownBounds(sat) : glsl::runningBounds(g, rho, sat, m);
          uint32_t act = glsl::pruneEdit(op, blend, dc, rho, f, sat, m);
          if (act == BL_PRUNE_KEEP) continue;
          (act == BL_PRUNE_DROP ? drops : restarts)++;
          for (int fi = 0; fi <= 100; ++fi)
            for (int ri = 0; ri <= 20; ++ri) {
              float fv = f.x + (f.y - f.x) * float(fi) / 100.0f;
              float d = dc - rho + 2.0f * rho * float(ri) / 20.0f;
              float out = glsl::combineEdit(fv, d, op, blend, blend > 0 ? inv : 0, sat);
              if (act == BL_PRUNE_DROP)
                ASSERT_EQ(out, fv) << op << " " << g << " " << dc;
              else
                ASSERT_EQ(out, glsl::combineEdit(sat, d, op, blend, blend > 0 ? inv : 0, sat))
                    << op << " " << g << " " << dc;
            }
        }
  EXPECT_GT(drops, 100u);  // both rules fire, or the test proves nothing
  EXPECT_GT(restarts, 100u);
}

TEST(Quantize, RoundsAndClamps) {
  using glsl::quantizeDistance;
  EXPECT_EQ(quantizeDistance(0.0f, 1.0f, 127.0f), 0);
  EXPECT_EQ(quantizeDistance(-0.0f, 1.0f, 127.0f), 0);
  EXPECT_EQ(quantizeDistance(5.0f, 1.0f, 127.0f), 127);
  EXPECT_EQ(quantizeDistance(-5.0f, 1.0f, 127.0f), -127);
  EXPECT_EQ(quantizeDistance(0.5f, 1.0f, 32767.0f), 16384);
}
