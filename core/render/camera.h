// camera.h — the render camera: bl::Camera (scene.h: eye, target, vertical fov) turned into a
// pinhole that gives one ray per pixel centre, and a default view that frames a box.
#pragma once
#include "../scene.h"
#include "../shapes.h"

namespace bl::render {

// Direction the default camera looks from (towards the box centre), before normalisation.
constexpr dvec3 kDefaultViewFrom{1.0, 0.7, 1.3};
constexpr double kDefaultFovDegrees = 45.0;

// A camera looking at the centre of `box` from kDefaultViewFrom, far enough that the box's
// bounding sphere fits both the vertical fov and the horizontal one (aspect = width / height).
Camera frameBox(const Aabb& box, double aspect, double fovDegrees = kDefaultFovDegrees);

struct Pinhole {
  dvec3 eye{0, 0, 0};
  dvec3 forward{0, 0, -1}, right{1, 0, 0}, up{0, 1, 0};  // orthonormal, right-handed
  double tanHalfY = 0;                                   // tan(fov / 2), vertical
  double tanHalfX = 0;                                   // tanHalfY * aspect
  int width = 0, height = 0;
};

// World up is +Y; when the view is (nearly) vertical, +Z stands in for it. eye == target looks
// down -Z.
Pinhole makePinhole(const Camera& camera, int width, int height);

// Unit direction of the ray through the centre of pixel (i, j); i to the right, j downwards
// (row 0 is the top of the image).
dvec3 pixelDirection(const Pinhole& pinhole, int i, int j);

}  // namespace bl::render
