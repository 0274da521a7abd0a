// orbit_camera.cpp — see orbit_camera.h.
#include "orbit_camera.h"

#include <algorithm>
#include <cmath>

namespace bl::app {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxPitch = 89.0 * kPi / 180.0;  // keeps the view off the up axis
constexpr double kOrbitRadiansPerPixel = 0.008;
}  // namespace

void OrbitCamera::set(const Camera& c) {
  m_target = c.target;
  const dvec3 d{c.eye[0] - c.target[0], c.eye[1] - c.target[1], c.eye[2] - c.target[2]};
  m_distance = std::max(1e-6, std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]));
  m_pitch = std::asin(std::clamp(d[1] / m_distance, -1.0, 1.0));
  m_yaw = std::atan2(d[0], d[2]);
  m_fov = c.fovDegrees;
  m_exact = c;
}

Camera OrbitCamera::camera() const {
  // Unmoved: exactly the given camera (screenshots then match `bricklayer render` bit for bit).
  if (m_exact) return *m_exact;
  const double cp = std::cos(m_pitch);
  Camera c;
  c.target = m_target;
  c.eye = {m_target[0] + m_distance * cp * std::sin(m_yaw),
           m_target[1] + m_distance * std::sin(m_pitch),
           m_target[2] + m_distance * cp * std::cos(m_yaw)};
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
  const dvec3 right{std::cos(m_yaw), 0, -std::sin(m_yaw)};
  const double sp = std::sin(m_pitch), cp = std::cos(m_pitch);
  const dvec3 up{-sp * std::sin(m_yaw), cp, -sp * std::cos(m_yaw)};
  for (int i = 0; i < 3; ++i)
    m_target[size_t(i)] += (-dx * right[size_t(i)] + dy * up[size_t(i)]) * perPixel;
}

void OrbitCamera::zoom(double wheelSteps) {
  m_exact.reset();
  m_distance = std::max(1e-4, m_distance * std::pow(0.9, wheelSteps));
}

}  // namespace bl::app
