// mesh_file.cpp — PLY and OBJ writers and readers (mesh_file.h).
#include "mesh_file.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace bl::mesh {
namespace {

bool endsWith(const std::string& s, const char* tail) {
  size_t n = std::strlen(tail);
  return s.size() >= n && s.compare(s.size() - n, n, tail) == 0;
}

void putU32(std::string& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(char(v >> (8 * i) & 0xff));
}
void putF32(std::string& out, float f) {
  uint32_t v;
  std::memcpy(&v, &f, 4);
  putU32(out, v);
}

std::string encodePly(const Mesh& m) {
  std::string out =
      "ply\nformat binary_little_endian 1.0\ncomment bricklayer: zero level set, marching "
      "tetrahedra\nelement vertex " +
      std::to_string(m.positions.size()) +
      "\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\nproperty "
      "float ny\nproperty float nz\n" +
      std::string(m.colors.empty()
                      ? ""
                      : "property uchar red\nproperty uchar green\nproperty uchar blue\n") +
      "element face " + std::to_string(m.triangles.size()) +
      "\nproperty list uchar int vertex_indices\nend_header\n";
  out.reserve(out.size() + m.positions.size() * 24 + m.triangles.size() * 13);
  for (size_t i = 0; i < m.positions.size(); ++i) {
    for (float f : m.positions[i]) putF32(out, f);
    for (float f : m.normals[i]) putF32(out, f);
    if (!m.colors.empty())
      for (uint8_t c : m.colors[i]) out.push_back(char(c));
  }
  for (const auto& t : m.triangles) {
    out.push_back(char(3));
    for (uint32_t v : t) putU32(out, v);
  }
  return out;
}

std::string encodeObj(const Mesh& m) {
  std::string out = "# bricklayer: zero level set, marching tetrahedra\n";
  char line[128];
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const auto& p = m.positions[i];
    if (m.colors.empty()) {
      std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", p[0], p[1], p[2]);
    } else {  // the common "v x y z r g b" extension (MeshLab, Blender), colour 0..1
      const auto& c = m.colors[i];
      std::snprintf(line, sizeof line, "v %.9g %.9g %.9g %.9g %.9g %.9g\n", p[0], p[1], p[2],
                    c[0] / 255.0, c[1] / 255.0, c[2] / 255.0);
    }
    out += line;
  }
  for (const auto& n : m.normals) {
    std::snprintf(line, sizeof line, "vn %.9g %.9g %.9g\n", n[0], n[1], n[2]);
    out += line;
  }
  for (const auto& t : m.triangles) {
    std::snprintf(line, sizeof line, "f %u//%u %u//%u %u//%u\n", t[0] + 1, t[0] + 1, t[1] + 1,
                  t[1] + 1, t[2] + 1, t[2] + 1);
    out += line;
  }
  return out;
}

Result<std::string> readWhole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot read: " + std::strerror(errno)};
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Result<Mesh> decodePly(const std::string& path, const std::string& data) {
  auto bad = [&](const std::string& why) { return Error{path + ": " + why}; };
  size_t end = data.find("end_header\n");
  if (data.compare(0, 4, "ply\n") != 0 || end == std::string::npos)
    return bad("not a PLY file (no 'ply' line or no 'end_header')");
  std::istringstream header(data.substr(0, end));
  std::string line;
  uint64_t vertices = 0, faces = 0;
  std::vector<std::string> vertexProps;
  bool inVertex = false, binary = false, listOk = false;
  while (std::getline(header, line)) {
    std::istringstream w(line);
    std::string k;
    w >> k;
    if (k == "format") {
      std::string f;
      w >> f;
      binary = f == "binary_little_endian";
      if (!binary) return bad("only binary_little_endian PLY is read (got '" + f + "')");
    } else if (k == "element") {
      std::string name;
      uint64_t n = 0;
      w >> name >> n;
      inVertex = name == "vertex";
      if (inVertex)
        vertices = n;
      else if (name == "face")
        faces = n;
      else
        return bad("unexpected element '" + name + "'");
    } else if (k == "property") {
      std::string type;
      w >> type;
      if (type == "list") {
        std::string countType, indexType, name;
        w >> countType >> indexType >> name;
        listOk = countType == "uchar" && (indexType == "int" || indexType == "uint");
        if (!listOk) return bad("face list must be 'uchar int' (got '" + line + "')");
      } else if (inVertex) {
        std::string name;
        w >> name;
        bool colour = name == "red" || name == "green" || name == "blue";
        if (type != (colour ? "uchar" : "float"))
          return bad("vertex property '" + name + "' is not " + (colour ? "uchar" : "float"));
        vertexProps.push_back(name);
      }
    }
  }
  const bool colors =
      vertexProps.size() == 9 || (vertexProps.size() == 6 && vertexProps[3] == "red");
  const size_t floats = vertexProps.size() - (colors ? 3 : 0);
  const bool normals = floats == 6;
  if (!binary || !(floats == 3 || normals) || vertexProps[0] != "x" || (faces > 0 && !listOk))
    return bad("expected float x y z [nx ny nz] [uchar red green blue] vertices and triangles");
  size_t pos = end + std::strlen("end_header\n");
  size_t stride = floats * 4 + (colors ? 3 : 0);
  if (vertices > (data.size() - pos) / stride || faces > (data.size() - pos) / 13)
    return bad("truncated (the header promises more than the file holds)");
  Mesh m;
  m.positions.resize(vertices);
  if (normals) m.normals.resize(vertices);
  if (colors) m.colors.resize(vertices);
  auto f32 = [&](size_t at) {
    float f;
    std::memcpy(&f, data.data() + at, 4);
    return f;
  };
  for (uint64_t i = 0; i < vertices; ++i, pos += stride)
    for (int k = 0; k < 3; ++k) {
      m.positions[i][k] = f32(pos + 4 * k);
      if (normals) m.normals[i][k] = f32(pos + 12 + 4 * k);
      if (colors) m.colors[i][k] = uint8_t(data[pos + floats * 4 + k]);
    }
  m.triangles.resize(faces);
  for (uint64_t i = 0; i < faces; ++i) {
    if (pos + 13 > data.size()) return bad("truncated in face " + std::to_string(i));
    if (uint8_t(data[pos]) != 3) return bad("face " + std::to_string(i) + " is not a triangle");
    for (int k = 0; k < 3; ++k) {
      uint32_t v;
      std::memcpy(&v, data.data() + pos + 1 + 4 * k, 4);
      if (v >= vertices) return bad("face " + std::to_string(i) + " names a missing vertex");
      m.triangles[i][k] = v;
    }
    pos += 13;
  }
  if (pos != data.size()) return bad("bytes after the last face");
  return m;
}

Result<Mesh> decodeObj(const std::string& path, const std::string& data) {
  Mesh m;
  std::istringstream in(data);
  std::string line;
  uint64_t number = 0;
  auto bad = [&](const std::string& why) {
    return Error{path + ": line " + std::to_string(number) + ": " + why};
  };
  while (std::getline(in, line)) {
    ++number;
    std::istringstream w(line);
    std::string k;
    w >> k;
    if (k == "v" || k == "vn") {
      std::array<float, 3> p;
      if (!(w >> p[0] >> p[1] >> p[2])) return bad("expected three numbers");
      (k == "v" ? m.positions : m.normals).push_back(p);
      double c[3];
      if (k == "v" && (w >> c[0] >> c[1] >> c[2])) {  // "v x y z r g b"
        if (m.colors.size() + 1 != m.positions.size()) return bad("colours on some vertices only");
        m.colors.push_back({uint8_t(std::lround(c[0] * 255)), uint8_t(std::lround(c[1] * 255)),
                            uint8_t(std::lround(c[2] * 255))});
      }
    } else if (k == "f") {
      std::array<uint32_t, 3> t;
      std::string corner;
      int n = 0;
      while (w >> corner) {
        if (n == 3) return bad("only triangles are read");
        unsigned long v = std::strtoul(corner.c_str(), nullptr, 10);
        if (v == 0 || v > m.positions.size()) return bad("face names a missing vertex");
        t[n++] = uint32_t(v - 1);
      }
      if (n != 3) return bad("a face needs three corners");
      m.triangles.push_back(t);
    } else if (!k.empty() && k[0] != '#') {
      return bad("unexpected '" + k + "'");
    }
  }
  if (!m.colors.empty() && m.colors.size() != m.positions.size())
    return Error{path + ": colours on some vertices only"};
  if (!m.normals.empty() && m.normals.size() != m.positions.size())
    return Error{path + ": " + std::to_string(m.normals.size()) + " normals for " +
                 std::to_string(m.positions.size()) + " vertices"};
  return m;
}

}  // namespace

Result<MeshFormat> meshFormatOf(const std::string& path) {
  if (endsWith(path, ".ply")) return MeshFormat::Ply;
  if (endsWith(path, ".obj")) return MeshFormat::Obj;
  return Error{path + ": unknown mesh format (the extension must be .ply or .obj)"};
}

Status writeMesh(const std::string& path, const Mesh& m) {
  auto format = meshFormatOf(path);
  if (!format) return Error{format.error()};
  std::string bytes = *format == MeshFormat::Ply ? encodePly(m) : encodeObj(m);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return Error{path + ": cannot write: " + std::strerror(errno)};
  bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  ok = std::fclose(f) == 0 && ok;
  if (!ok) return Error{path + ": cannot write: " + std::strerror(errno)};
  return Ok{};
}

Result<Mesh> readMesh(const std::string& path) {
  auto format = meshFormatOf(path);
  if (!format) return Error{format.error()};
  auto data = readWhole(path);
  if (!data) return Error{data.error()};
  return *format == MeshFormat::Ply ? decodePly(path, *data) : decodeObj(path, *data);
}

}  // namespace bl::mesh
