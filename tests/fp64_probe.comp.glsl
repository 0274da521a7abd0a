#version 460
// A compute shader that uses a double: tests/CMakeLists.txt's spirv_no_fp64_catches_a_double
// shows that shaders/check_spirv_fp32.cmake rejects it. Never embedded or run.
layout(local_size_x = 1) in;
layout(std430, binding = 0) buffer Data { float value; };
void main() { value = float(sqrt(double(value))); }
