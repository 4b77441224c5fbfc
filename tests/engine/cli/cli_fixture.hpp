// The command-line tests' fixture (test_cli.cpp, test_reliability.cpp):
// a small valid scene (kBase), a temporary directory per test, cli_main()
// called in-process with its exit status and both streams, and the text
// helpers that locate a line of a scene.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli.hpp"

#ifndef IMPACT_SOURCE_DIR
#error "IMPACT_SOURCE_DIR must be defined (tests/engine/CMakeLists.txt)"
#endif

namespace impact::cli_test {

namespace fs = std::filesystem;

inline const std::string kBarScene = std::string(IMPACT_SOURCE_DIR) + "/demos/bar/bar.yaml";

// A small valid scene, block style so that every key has its own line. Its
// output.dir is replaced by an absolute path inside the temporary directory
// (SceneDir below), so that "nothing written" covers it as well as --out.
inline const std::string kBase = R"(title: cli test
dimension: 3d
end_time: 1.0e-6
time_step:
  cfl: 0.9
materials:
  al:
    model: elastic
    density: 2700
    young: 70.0e9
    poisson: 0.3
bodies:
  - name: bar
    type: deformable
    material: al
    mesh:
      generate: box
      size: [0.01, 0.01, 0.04]
      cells: [1, 1, 4]
      origin: [0, 0, 1.0e-7]
    element: hex8
    initial_velocity: [0, 0, -10.0]
  - name: wall
    type: surface
    shape:
      plane:
        point: [0, 0, 0]
        normal: [0, 0, 1]
contacts:
  - pair: [bar, wall]
    friction: 0.0
boundary_conditions:
  - nodes:
      body: bar
      box: [[-1, -1, 0.039], [1, 1, 1]]
    fix: [x, y]
output:
  dir: SCENE_OUT
  frames: 2
  history_interval: 1.0e-7
)";

// `text` with the first `from` replaced by `to` (which must be there).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the scene";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// 1-based line of the first line of `text` that contains `needle`.
inline int line_with(const std::string& text, const std::string& needle) {
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.find(needle) != std::string::npos) return n;
  ADD_FAILURE() << "'" << needle << "' not in the scene";
  return -1;
}

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// `s` cut at every `sep`.
inline std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string part;
  std::istringstream in(s);
  while (std::getline(in, part, sep)) out.push_back(part);
  return out;
}

// A fresh temporary directory, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    path_ = fs::temp_directory_path() /
            ("impact_test_cli_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(path_))
      names.push_back(e.path().filename().string());
    return names;
  }

 private:
  fs::path path_;
};

struct Outcome {
  int code = -1;
  std::string out, err;
};

inline Outcome cli(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  Outcome r;
  r.code = cli_main(args, out, err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

// Writes `scene` (SCENE_OUT -> DIR/scene_out) as DIR/bad.yaml, runs
// `impact run bad.yaml --out DIR/out --quiet [extra...]` and checks the
// bad-input contract: exit 2, `expected` in the error text, nothing written
// (neither --out nor the scene's output.dir exists; bad.yaml alone in DIR).
struct BadRun {
  TempDir dir;
  std::string file;
  Outcome r;
};

inline void run_bad(BadRun& b, const std::string& scene,
                    const std::vector<std::string>& extra = {}) {
  b.file = (b.dir.path() / "bad.yaml").string();
  { std::ofstream(b.file) << replaced(scene, "SCENE_OUT", (b.dir.path() / "scene_out").string()); }
  std::vector<std::string> args{"run",     b.file,      "--out", (b.dir.path() / "out").string(),
                                "--quiet", "--threads", "1"};
  args.insert(args.end(), extra.begin(), extra.end());
  b.r = cli(args);
}

inline void expect_nothing_written(const BadRun& b) {
  EXPECT_FALSE(fs::exists(b.dir.path() / "out")) << "--out directory created for a bad input";
  EXPECT_FALSE(fs::exists(b.dir.path() / "scene_out")) << "output.dir created for a bad input";
  EXPECT_EQ(b.dir.entries(), std::vector<std::string>{"bad.yaml"})
      << "files written beside the scene";
}

// The "FILE:LINE: KEY:" prefix of SCENE.md for a value of the scene file.
inline std::string located(const BadRun& b, int line, const std::string& key) {
  return b.file + ":" + std::to_string(line) + ": " + key + ":";
}

#define EXPECT_BAD_INPUT(b, needle)                      \
  do {                                                   \
    EXPECT_EQ((b).r.code, 2) << "err: " << (b).r.err;    \
    EXPECT_NE((b).r.err.find(needle), std::string::npos) \
        << "expected '" << (needle) << "' in err:\n"     \
        << (b).r.err;                                    \
    expect_nothing_written(b);                           \
  } while (0)

}  // namespace impact::cli_test
