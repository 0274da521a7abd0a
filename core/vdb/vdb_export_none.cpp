// vdb_export_none.cpp — vdb_export.h in a build without OpenVDB: every call says so.
#include "vdb_export.h"

namespace bl::vdb {
namespace {
Error missing(const std::string& path) {
  return Error{path +
               ": this build has no OpenVDB (install libopenvdb-dev and rebuild to write .vdb)"};
}
}  // namespace

bool available() {
  return false;
}
Status writeLevelSet(const std::string& path, const BrickAtlas&) {
  return missing(path);
}
Result<LevelSetProbe> probeLevelSet(const std::string& path) {
  return missing(path);
}
Status compareLevelSet(const std::string& path, const BrickAtlas&) {
  return missing(path);
}

}  // namespace bl::vdb
