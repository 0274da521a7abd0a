// spirv_no_contraction — build-time tool: decorates every floating-point arithmetic result of a
// SPIR-V module with NoContraction, so no driver fuses a*b+c into a fused multiply-add (the
// NVIDIA driver does, unless told not to; lavapipe and the C++ reference never do). GLSL's
// `precise` does the same for one expression; this does it for all of them.
//   usage: bl_spirv_no_contraction IN.spv OUT.spv
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <set>
#include <vector>

namespace {
constexpr uint32_t kMagic = 0x07230203;
constexpr uint32_t kOpDecorate = 71;
constexpr uint32_t kOpFunction = 54;
constexpr uint32_t kNoContraction = 42;

bool isFloatArithmetic(uint32_t op) {
  switch (op) {
    case 127:  // OpFNegate
    case 129:  // OpFAdd
    case 131:  // OpFSub
    case 133:  // OpFMul
    case 136:  // OpFDiv
    case 140:  // OpFRem
    case 141:  // OpFMod
    case 142:  // OpVectorTimesScalar
    case 143:  // OpMatrixTimesScalar
    case 144:  // OpVectorTimesMatrix
    case 145:  // OpMatrixTimesVector
    case 146:  // OpMatrixTimesMatrix
    case 148:  // OpDot
      return true;
    default:
      return false;
  }
}
bool isAnnotation(uint32_t op) {
  return (op >= 71 && op <= 75) || op == 332 || op == 5632 || op == 5633;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s IN.spv OUT.spv\n", argv[0]);
    return 2;
  }
  std::ifstream in(argv[1], std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) {
    std::fprintf(stderr, "%s: cannot read\n", argv[1]);
    return 1;
  }
  if (bytes.size() < 20 || bytes.size() % 4) {
    std::fprintf(stderr, "%s: not a SPIR-V module (size %zu)\n", argv[1], bytes.size());
    return 1;
  }
  std::vector<uint32_t> w(bytes.size() / 4);
  for (size_t i = 0; i < w.size(); ++i)
    w[i] = uint32_t(uint8_t(bytes[4 * i])) | uint32_t(uint8_t(bytes[4 * i + 1])) << 8 |
           uint32_t(uint8_t(bytes[4 * i + 2])) << 16 | uint32_t(uint8_t(bytes[4 * i + 3])) << 24;
  if (w[0] != kMagic) {
    std::fprintf(stderr, "%s: bad SPIR-V magic\n", argv[1]);
    return 1;
  }
  // One pass: where annotations end, which ids are already NoContraction, which need it.
  size_t insertAt = 0, firstFunction = 0;
  std::set<uint32_t> decorated;
  std::vector<uint32_t> targets;
  for (size_t i = 5; i < w.size();) {
    uint32_t count = w[i] >> 16, op = w[i] & 0xffff;
    if (count == 0 || i + count > w.size()) {
      std::fprintf(stderr, "%s: malformed instruction at word %zu\n", argv[1], i);
      return 1;
    }
    if (op == kOpFunction && !firstFunction) firstFunction = i;
    if (isAnnotation(op) && !firstFunction) insertAt = i + count;
    if (op == kOpDecorate && count >= 3 && w[i + 2] == kNoContraction) decorated.insert(w[i + 1]);
    if (isFloatArithmetic(op) && count >= 3) targets.push_back(w[i + 2]);
    i += count;
  }
  if (!insertAt) {
    std::fprintf(stderr, "%s: no annotation section found\n", argv[1]);
    return 1;
  }
  std::vector<uint32_t> add;
  for (uint32_t id : targets)
    if (decorated.insert(id).second) add.insert(add.end(), {(3u << 16) | kOpDecorate, id, kNoContraction});
  w.insert(w.begin() + long(insertAt), add.begin(), add.end());
  std::ofstream out(argv[2], std::ios::binary);
  for (uint32_t v : w) {
    char b[4] = {char(v & 0xff), char((v >> 8) & 0xff), char((v >> 16) & 0xff), char(v >> 24)};
    out.write(b, 4);
  }
  if (!out) {
    std::fprintf(stderr, "%s: cannot write\n", argv[2]);
    return 1;
  }
  return 0;
}
