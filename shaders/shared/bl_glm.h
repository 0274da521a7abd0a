// bl_glm.h — GLM, configured once for all of bricklayer's C++ (host math and the C++ side of
// bl_lang.h). Include this, never a <glm/...> header directly: every translation unit must see
// GLM with the same settings (they change types' layouts and constructors).
//
//   GLM_FORCE_PURE           no SIMD code paths: GLM's SSE/NEON dot, length and normalize sum in
//                            another order than GLSL on lavapipe, and the CPU reference must give
//                            the GPU's bits (GLM leaves intrinsics off by default too; said here
//                            so that no -march or GLM_FORCE_INTRINSICS elsewhere turns them on).
//   GLM_FORCE_XYZW_ONLY      components are x, y, z, w only: no r/g/b/a or s/t/p/q aliases and
//                            no swizzles, the subset that shared code may use (bl_lang.h rules).
//   GLM_FORCE_EXPLICIT_CTOR  no implicit conversion between vector types of other component
//                            types (uvec3 -> vec3): shared code spells every conversion, which
//                            reads the same in GLSL.
//   GLM_FORCE_DEPTH_ZERO_TO_ONE  clip-space depth 0..1 (Vulkan, D3D12) for glm::perspective etc.
// Not set: GLM_FORCE_CTOR_INIT (it makes GLM's copy constructor and assignment user-provided, so
// the structs shared with the GPU would stop being trivially copyable and could not be memcpy'd;
// without it `vec3 v;` is uninitialized, as in GLSL, and `vec3 v{}` / `vec3()` is zero),
// GLM_FORCE_SWIZZLE (see above), GLM_FORCE_QUAT_DATA_WXYZ (glm::qua stores x, y, z, w,
// like bl::dquat; note its constructor takes (w, x, y, z)), GLM_FORCE_DEFAULT_ALIGNED_GENTYPES
// (needs SIMD, and would make vec3 16 bytes; bl_lang.h aligns its vec4 itself).
//
// Every bricklayer target builds with -ffp-contract=off (bl_target_defaults): GLM's a*b+c stays
// a multiply and an add, as on the GPU.
#ifndef BL_GLM_H
#define BL_GLM_H

#ifndef __cplusplus
#error "bl_glm.h is C++ only (bl_lang.h includes it on its C++ side)"
#endif
#ifdef GLM_SETUP_INCLUDED
#error "a GLM header was included before shaders/shared/bl_glm.h, with other settings"
#endif

#define GLM_FORCE_PURE
#define GLM_FORCE_XYZW_ONLY
#define GLM_FORCE_EXPLICIT_CTOR
#define GLM_FORCE_DEPTH_ZERO_TO_ONE

#include <glm/common.hpp>
#include <glm/exponential.hpp>
#include <glm/geometric.hpp>
#include <glm/integer.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <glm/ext/quaternion_double.hpp>
#include <glm/ext/quaternion_float.hpp>
#include <glm/gtc/quaternion.hpp>

#endif  // BL_GLM_H
