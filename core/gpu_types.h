// gpu_types.h — the shared C++/GLSL structs and library functions, seen from C++.
#pragma once
#include "../shaders/lib/cull.h"
#include "../shaders/lib/hierarchy.h"
#include "../shaders/shared/bl_types.h"
