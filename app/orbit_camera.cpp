// orbit_camera.cpp — see orbit_camera.h.
#include "orbit_camera.h"

#include <algorithm>
#include <cmath>

#include "core/glm_convert.h"

namespace bl::app {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxPitch = 89.0 * kPi / 180.0;  // keeps the view off the up axis
constexpr double kOrbitRadiansPerPixel = 0.008;
}  // namespace

void OrbitCamera::set(const Camera& c) {
  m_target = toGlm(c.target);
  const glm::dvec3 d = toGlm(c.eye) - m_target;
  m_distance = std::max(1e-6, glm::length(d));
  m_pitch = std::asin(std::clamp(d.y / m_distance, -1.0, 1.0));
  m_yaw = std::atan2(d.x, d.z);
  m_fov = c.fovDegrees;
  m_exact = c;
}

glm::dvec3 OrbitCamera::offsetDirection() const {
  const double cp = std::cos(m_pitch);
  return {cp * std::sin(m_yaw), std::sin(m_pitch), cp * std::cos(m_yaw)};
}

Camera OrbitCamera::camera() const {
  // Unmoved: exactly the given camera (screenshots then match `bricklayer render` bit for bit).
  if (m_exact) return *m_exact;
  Camera c;
  c.target = fromGlm(m_target);
  c.eye = fromGlm(m_target + m_distance * offsetDirection());
  c.fovDegrees = m_fov;
  return c;
}

void OrbitCamera::orbit(double dx, double dy) {
  m_exact.reset();
  m_yaw -= dx * kOrbitRadiansPerPixel;
  m_pitch = std::clamp(m_pitch + dy * kOrbitRadiansPerPixel, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::pan(double dx, double dy, double height) {
  m_exact.reset();
  // One pixel moves the target by the world size of a pixel at the target's distance.
  const double perPixel = 2.0 * m_distance * std::tan(m_fov * kPi / 360.0) / std::max(1.0, height);
  // The screen's right and up at the target: right is horizontal, up = right x view.
  const glm::dvec3 view = -offsetDirection();
  const glm::dvec3 right(std::cos(m_yaw), 0, -std::sin(m_yaw));
  const glm::dvec3 up = glm::cross(right, view);
  m_target += (-dx * right + dy * up) * perPixel;
}

void OrbitCamera::zoom(double wheelSteps) {
  m_exact.reset();
  m_distance = std::max(1e-4, m_distance * std::pow(0.9, wheelSteps));
}

}  // namespace bl::app
