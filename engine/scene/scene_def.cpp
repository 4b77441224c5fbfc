// SceneError's message: "FILE:LINE: KEY: what is wrong" (SCENE.md, the
// loader's contract), or "--set KEY: what is wrong" for a value that a
// command-line override put there, since no line of the file holds it.
#include "scene/scene_def.hpp"

namespace impact {
namespace {

std::string locate(const SourceRef& where) {
  // Appends rather than "a" + b: GCC 12 warns falsely (-Wrestrict, PR105651)
  // on operator+(const char*, std::string&&).
  std::string s;
  const auto add = [&s](const std::string& part) { s.append(part).append(": "); };
  if (!where.set_key.empty()) {
    add("--set " + where.set_key);
    // Under a --set of a whole map the key says which part is wrong.
    if (!where.key.empty() && where.key != where.set_key) add(where.key);
    return s;
  }
  if (!where.file.empty())
    add(where.line > 0 ? where.file + ":" + std::to_string(where.line) : where.file);
  if (!where.key.empty()) add(where.key);
  return s;
}

}  // namespace

SceneError::SceneError(const SourceRef& where, const std::string& what)
    : std::runtime_error(locate(where) + what) {}

}  // namespace impact
