// mesh_file.h — meshes to and from files: PLY (binary little-endian: float x y z nx ny nz
// [uchar red green blue] per vertex, uchar-counted int index lists) and Wavefront OBJ
// (v x y z [r g b] / vn / f a//a, 1-based). The format follows the extension, .ply or .obj
// (docs/FORMATS.md, "Meshes").
#pragma once
#include <string>

#include "../result.h"
#include "mesh.h"

namespace bl::mesh {

enum class MeshFormat { Ply, Obj };
// The format of a path by its extension; error "<path>: ..." naming the accepted ones.
Result<MeshFormat> meshFormatOf(const std::string& path);

// Error: "<path>: cannot write: <reason>".
Status writeMesh(const std::string& path, const Mesh& m);
// Reads what writeMesh writes (and plain PLY / OBJ of the same shape: triangles, optional
// normals); error "<path>: <reason>". Polygons with more than 3 corners are refused.
Result<Mesh> readMesh(const std::string& path);

}  // namespace bl::mesh
