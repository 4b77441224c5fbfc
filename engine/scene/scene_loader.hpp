// Reads a scene file (../shared/SCENE.md) into a SceneDef. Every key is
// checked: unknown keys, missing keys, wrong types and out-of-range values
// throw SceneError with "FILE:LINE: KEY: what is wrong".
#pragma once

#include <string>
#include <vector>

#include "scene/scene_def.hpp"

namespace impact {

// `overrides` are the --set KEY=VALUE strings of the command line, applied to
// the YAML tree (dotted path, sequence items by index) before validation; an
// override whose path does not exist is an error naming the --set argument.
SceneDef load_scene(const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace impact
