// glm_convert.h — scene.h's plain arrays (dvec3, dquat: what the scene file and every API in
// core hand around) to GLM's double types and back, for host-side math (rotations, cameras).
#pragma once
#include "../shaders/shared/bl_glm.h"
#include "scene.h"

namespace bl {

inline glm::dvec3 toGlm(const dvec3& v) { return {v[0], v[1], v[2]}; }
inline dvec3 fromGlm(const glm::dvec3& v) { return {v.x, v.y, v.z}; }
// dquat is x, y, z, w; glm::dquat stores x, y, z, w too, but its constructor takes (w, x, y, z).
inline glm::dquat toGlm(const dquat& q) { return {q[3], q[0], q[1], q[2]}; }
inline dquat fromGlm(const glm::dquat& q) { return {q.x, q.y, q.z, q.w}; }

}  // namespace bl
