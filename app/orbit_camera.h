// orbit_camera.h — the viewers' camera (Vulkan and D3D12): yaw/pitch/distance around a target point
// (world up +Y). Left-drag orbits, right/middle-drag pans, the wheel zooms; converts to bl::Camera.
#pragma once
#include <optional>

#include "core/scene.h"
#include "shaders/shared/bl_glm.h"

namespace bl::app {

class OrbitCamera {
 public:
  void set(const Camera& camera);  // keeps the eye, target and fov of `camera`
  Camera camera() const;
  // dx, dy in pixels of a window `height` pixels tall.
  void orbit(double dx, double dy);
  void pan(double dx, double dy, double height);
  void zoom(double wheelSteps);  // > 0: closer; each step 10%

 private:
  // The view direction (from the target to the eye) of yaw/pitch: unit length.
  glm::dvec3 offsetDirection() const;

  glm::dvec3 m_target{0, 0, 0};
  double m_yaw = 0, m_pitch = 0;  // radians; pitch within +-89 degrees
  double m_distance = 5;
  double m_fov = 45;
  std::optional<Camera> m_exact;  // the camera given to set(), until the first move
};

}  // namespace bl::app
