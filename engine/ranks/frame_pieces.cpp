// frame_pieces.hpp: a rank's pieces of a frame.
#include "ranks/frame_pieces.hpp"

#include <cstdio>
#include <filesystem>

namespace impact {

void write_frame_pieces(const LocalModel& lm, const StepView& view, const std::string& dir,
                        int index) {
  const Model& m = view.model();
  const unsigned fields = frame_fields(m);
  char idx[16];
  std::snprintf(idx, sizeof idx, "%06d", index);
  FrameData fd;
  std::vector<int> keep;
  for (int b = 0; b < static_cast<int>(m.bodies.size()); ++b) {
    if (lm.body_count[b] == 0) continue;  // a surface
    fill_body_frame(view, b, fields, fd);
    const std::size_t np = fd.points.size() / 3;
    // The points the piece's cells use, in order (a placeholder or a
    // surface node another rank's cells use is left out); none of a rigid
    // body but on rank 0.
    const bool empty = m.bodies[b].type == BodyType::rigid && lm.rank != 0;
    std::vector<int> at(np, -1);
    if (empty) {
      fd.connectivity.clear();
    } else {
      for (int c : fd.connectivity) at[c] = 0;
    }
    keep.clear();
    for (std::size_t i = 0; i < np; ++i)
      if (at[i] == 0) {
        at[i] = static_cast<int>(keep.size());
        keep.push_back(static_cast<int>(i));
      }
    for (int& c : fd.connectivity) c = at[c];
    auto compact = [&](std::vector<double>& v, std::size_t width) {
      for (std::size_t k = 0; k < keep.size(); ++k)
        for (std::size_t j = 0; j < width; ++j) v[k * width + j] = v[keep[k] * width + j];
      v.resize(keep.size() * width);
    };
    compact(fd.points, 3);
    for (FrameArray& a : fd.point_data) compact(a.values, static_cast<std::size_t>(a.components));
    if (empty)
      for (FrameArray& a : fd.cell_data) a.values.clear();
    const std::string name = piece_name(m.bodies[b].name, idx, lm.rank);
    write_vtu((std::filesystem::path(dir) / "frames" / name).string(), fd);
  }
}

}  // namespace impact
