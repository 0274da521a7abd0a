// Scene generators: deterministic, always valid, and covering what the tests built on them need
// (every shape, every op, hard and smooth, rotations, scales, chains of smooth blends).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <set>
#include <string>

#include "core/generate.h"
#include "core/scene_json.h"
#include "core/shapes.h"

using namespace bl;

namespace {
uint64_t fnv1a(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}
}  // namespace

TEST(Generate, RandomScenesParseAndRoundTrip) {
  for (uint64_t seed = 0; seed < 200; ++seed) {
    Scene s = randomScene(seed, RandomSceneOptions{});
    std::string text = sceneToJson(s);
    auto r = parseScene(text, "random-" + std::to_string(seed));
    ASSERT_TRUE(r.ok()) << r.error() << "\n" << text;
    EXPECT_EQ(sceneToJson(*r), text) << "seed " << seed;
  }
}

TEST(Generate, RandomScenesCoverEverything) {
  std::set<Shape> shapes;
  std::set<Op> ops;
  int hard = 0, smooth = 0, rotated = 0, scaled = 0, chained = 0, edits = 0;
  for (uint64_t seed = 0; seed < 200; ++seed) {
    Scene s = randomScene(seed, RandomSceneOptions{});
    ASSERT_GE(s.edits.size(), 1u);
    ASSERT_LE(s.edits.size(), 12u);
    EXPECT_EQ(s.edits[0].op, Op::Union) << "seed " << seed;
    EXPECT_EQ(s.voxelSize, 0.05);
    for (size_t i = 0; i < s.edits.size(); ++i) {
      const Edit& e = s.edits[i];
      ++edits;
      shapes.insert(e.shape);
      ops.insert(e.op);
      (e.blend > 0 ? smooth : hard)++;
      rotated += e.rotation != dquat{0, 0, 0, 1};
      scaled += e.scale != 1.0;
      for (double p : e.position) EXPECT_LE(std::fabs(p), 1.0);
      // A smooth edit whose bounds overlap the previous edit's: a chain of blends.
      if (i > 0 && e.blend > 0) {
        Aabb a = editWorldBounds(e, e.blend), b = editWorldBounds(s.edits[i - 1], 0);
        bool overlap = true;
        for (int k = 0; k < 3; ++k) overlap &= a.lo[k] <= b.hi[k] && b.lo[k] <= a.hi[k];
        chained += overlap;
      }
    }
  }
  EXPECT_EQ(shapes.size(), size_t(kShapeCount));
  EXPECT_EQ(ops.size(), 3u);
  EXPECT_GT(hard, edits / 4);
  EXPECT_GT(smooth, edits / 3);
  EXPECT_GT(rotated, edits / 2);
  EXPECT_GT(scaled, edits / 4);
  EXPECT_GT(chained, edits / 5);
}

TEST(Generate, RandomSceneOptions) {
  RandomSceneOptions o{.minEdits = 5, .maxEdits = 5, .voxelSize = 0.01, .extent = 10};
  Scene s = randomScene(3, o);
  EXPECT_EQ(s.edits.size(), 5u);
  EXPECT_EQ(s.voxelSize, 0.01);
  for (const Edit& e : s.edits)
    for (double p : e.position) EXPECT_LE(std::fabs(p), 10.0);
  EXPECT_TRUE(parseScene(sceneToJson(s), "x").ok());
  // minEdits > maxEdits: maxEdits is raised.
  EXPECT_EQ(randomScene(3, RandomSceneOptions{.minEdits = 7, .maxEdits = 2}).edits.size(), 7u);
  EXPECT_EQ(randomScene(3, RandomSceneOptions{.minEdits = 0, .maxEdits = 0}).edits.size(), 1u);
}

TEST(Generate, Deterministic) {
  EXPECT_EQ(sceneToJson(randomScene(42, {})), sceneToJson(randomScene(42, {})));
  EXPECT_NE(sceneToJson(randomScene(42, {})), sceneToJson(randomScene(43, {})));
  EXPECT_EQ(sceneToJson(dropsScene({})), sceneToJson(dropsScene({})));
  EXPECT_NE(sceneToJson(dropsScene({.seed = 2})), sceneToJson(dropsScene({})));
}

// The generators use only correctly rounded arithmetic, so these texts are the same on every
// platform. If a generator is changed on purpose, update the hashes (and the brick counts in
// docs/FORMATS.md): benchmark figures taken with the old scene no longer compare.
TEST(Generate, GoldenHashes) {
  EXPECT_EQ(fnv1a(sceneToJson(dropsScene({}))), 7814585178532163258ull) << "drops";
  EXPECT_EQ(fnv1a(sceneToJson(randomScene(1, {}))), 5243297920290529289ull) << "random 1";
}

TEST(Generate, DropsScene) {
  Scene s = dropsScene({});
  ASSERT_EQ(s.edits.size(), 1024u);
  EXPECT_EQ(s.voxelSize, 0.02);
  ASSERT_TRUE(s.camera);
  auto r = parseScene(sceneToJson(s), "drops");
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(s.edits[0].shape, Shape::Box);  // the pool
  EXPECT_EQ(s.edits[0].op, Op::Union);
  int capsules = 0, subtracts = 0;
  Aabb bounds;
  for (size_t i = 1; i < s.edits.size(); ++i) {
    const Edit& e = s.edits[i];
    EXPECT_TRUE(e.shape == Shape::Sphere || e.shape == Shape::Capsule);
    capsules += e.shape == Shape::Capsule;
    subtracts += e.op == Op::Subtract;
    EXPECT_GT(e.blend, 0.0);  // every drop is smooth
    bounds.extend(editWorldBounds(e, 0));
    if (i > 1) {
      EXPECT_LE(s.edits[i - 1].position[0], e.position[0]);  // sorted along x
    }
  }
  EXPECT_GT(capsules, 50);
  EXPECT_GT(subtracts, 10);
  EXPECT_LT(subtracts, 100);
  // Bounded: the same region whatever the edit count.
  Aabb pool = editWorldBounds(s.edits[0], 0);
  for (int k : {0, 2}) {
    EXPECT_GE(bounds.lo[k], pool.lo[k] - 0.5);
    EXPECT_LE(bounds.hi[k], pool.hi[k] + 0.5);
  }
  EXPECT_GE(bounds.lo[1], pool.lo[1] - 0.5);  // capsules near y = 0 may reach under the pool
  EXPECT_LE(bounds.hi[1], 3.2);               // drops up to 1.5 x 1.7 above the pool, plus a radius
  EXPECT_EQ(dropsScene({.voxelSize = 0.007}).voxelSize, 0.007);
}

TEST(Generate, DropsEditCounts) {
  EXPECT_EQ(dropsScene({.edits = 1}).edits.size(), 1u);
  EXPECT_EQ(dropsScene({.edits = 2}).edits.size(), 2u);
  Scene big = dropsScene({.edits = kMaxEdits});
  EXPECT_EQ(big.edits.size(), size_t(kMaxEdits));
  EXPECT_TRUE(parseScene(sceneToJson(big), "big").ok());
}

TEST(Generate, GenCommand) {
  std::string out = ::testing::TempDir() + "bl_gen_test.json";
  std::string cmd =
      std::string(BL_CLI_PATH) + " gen drops --edits 50 --seed 3 --voxel-size 0.04 > " + out;
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  auto r = loadScene(out);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->edits.size(), 50u);
  EXPECT_EQ(r->voxelSize, 0.04);
  EXPECT_EQ(sceneToJson(*r), sceneToJson(dropsScene({.edits = 50, .seed = 3, .voxelSize = 0.04})));
  cmd = std::string(BL_CLI_PATH) + " gen random --seed 9 --max-edits 30 > " + out;
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  auto q = loadScene(out);
  ASSERT_TRUE(q.ok()) << q.error();
  EXPECT_EQ(sceneToJson(*q), sceneToJson(randomScene(9, {.maxEdits = 30})));
  auto status = [](const std::string& args) {
    int rc = std::system((std::string(BL_CLI_PATH) + " gen " + args + " >/dev/null 2>&1").c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  };
  EXPECT_EQ(status("--help"), 0);
  EXPECT_EQ(status(""), 2);
  EXPECT_EQ(status("lumps"), 2);
  EXPECT_EQ(status("drops --edits 0"), 2);
  EXPECT_EQ(status("drops --edits 70000"), 2);
  EXPECT_EQ(status("drops --edits x"), 2);
  EXPECT_EQ(status("drops --voxel-size 0"), 2);
  EXPECT_EQ(status("drops --max-edits 3"), 2);
  EXPECT_EQ(status("random --edits 3"), 2);
  EXPECT_EQ(status("random --frobnicate"), 2);
  EXPECT_EQ(status("random extra"), 2);
}
