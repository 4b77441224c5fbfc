// The fuzz targets' shared part: the loaders read files, so each input is
// written to a file of this process (its name ending as the reader expects)
// and read back by path. What the loaders may throw for a bad input is
// SceneError (file:line:key, exit 2 in the CLI); anything else escaping
// them is a finding, reported by abort() so that libFuzzer keeps the input.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>

#include "scene/scene_def.hpp"

namespace impact::fuzz {

inline std::string input_file(const std::uint8_t* data, std::size_t size, const char* suffix) {
  const std::string path =
      "/tmp/impact_fuzz_" + std::to_string(::getpid()) + suffix;  // one per process and kind
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

// Runs `load`; a SceneError is the expected answer to a bad input.
template <class F>
void expect_scene_error_only(F&& load) {
  try {
    load();
  } catch (const SceneError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "not a SceneError: %s\n", e.what());
    std::abort();
  }
}

}  // namespace impact::fuzz
