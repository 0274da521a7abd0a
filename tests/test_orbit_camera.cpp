// OrbitCamera (app/orbit_camera.h), the camera of both viewers: the given camera stays exact
// until moved; orbit keeps the distance, zoom scales it, pan moves eye and target together,
// pitch stops short of the up axis.
#include <gtest/gtest.h>

#include <cmath>

#include "app/orbit_camera.h"

using bl::Camera;
using bl::dvec3;
using bl::app::OrbitCamera;

namespace {
double distance(const dvec3& a, const dvec3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}
Camera start() {
  Camera c;
  c.eye = {2.6, 2.1, 3.4};
  c.target = {0, 0.4, 0};
  c.fovDegrees = 32;
  return c;
}
}  // namespace

TEST(OrbitCamera, ExactUntilMoved) {
  OrbitCamera o;
  o.set(start());
  const Camera c = o.camera();
  EXPECT_EQ(c.eye, start().eye);  // bit for bit: screenshots match `render`
  EXPECT_EQ(c.target, start().target);
  EXPECT_EQ(c.fovDegrees, 32);
}

TEST(OrbitCamera, OrbitKeepsDistanceZoomScalesIt) {
  OrbitCamera o;
  o.set(start());
  const double d0 = distance(start().eye, start().target);
  o.orbit(40, -25);
  Camera c = o.camera();
  EXPECT_NEAR(distance(c.eye, c.target), d0, 1e-9);
  EXPECT_GT(distance(c.eye, start().eye), 0.1);  // it moved
  EXPECT_EQ(c.target, start().target);
  o.zoom(1);
  c = o.camera();
  EXPECT_NEAR(distance(c.eye, c.target), 0.9 * d0, 1e-9);
  o.zoom(-2);
  EXPECT_NEAR(distance(o.camera().eye, o.camera().target), 0.9 / 0.81 * d0, 1e-9);
}

TEST(OrbitCamera, PanMovesEyeAndTargetTogether) {
  OrbitCamera o;
  o.set(start());
  o.orbit(0, 0);  // leaves the exact camera, same place
  const Camera before = o.camera();
  o.pan(30, 10, 540);
  const Camera after = o.camera();
  const dvec3 dt{after.target[0] - before.target[0], after.target[1] - before.target[1],
                 after.target[2] - before.target[2]};
  const dvec3 de{after.eye[0] - before.eye[0], after.eye[1] - before.eye[1],
                 after.eye[2] - before.eye[2]};
  for (size_t i = 0; i < 3; ++i) EXPECT_NEAR(dt[i], de[i], 1e-9);
  EXPECT_GT(distance(after.target, before.target), 1e-3);
  // The move is across the view: perpendicular to the viewing direction.
  const dvec3 view{before.target[0] - before.eye[0], before.target[1] - before.eye[1],
                   before.target[2] - before.eye[2]};
  EXPECT_NEAR(dt[0] * view[0] + dt[1] * view[1] + dt[2] * view[2], 0, 1e-9);
}

TEST(OrbitCamera, PitchStopsShortOfTheUpAxis) {
  OrbitCamera o;
  o.set(start());
  o.orbit(0, 1e6);  // far past straight up or down
  const Camera c = o.camera();
  const double d = distance(c.eye, c.target);
  const double sinPitch = std::fabs(c.eye[1] - c.target[1]) / d;
  EXPECT_LT(sinPitch, std::sin(89.5 * 3.14159265358979 / 180));
  EXPECT_GT(sinPitch, std::sin(88.5 * 3.14159265358979 / 180));
}
