// What the exchange tests share: a box whose every corner slot holds a
// different force, the slots a rank keeps of it, and the one-process gather.
#pragma once

#include <bit>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "elements/compute_internal_forces.hpp"
#include "ranks/partition.hpp"
#include "setup/build_model.hpp"
#include "test_support.hpp"

namespace impact::test {

// A box with its nodes moved and given random velocities (the same on
// every rank: a fixed seed), its element forces computed once, so that
// every corner slot holds a different, non-zero force.
inline Model distorted_box(std::array<int, 3> cells, const std::string& element = "hex8") {
  SceneDef s = block_scene(Dimension::three_d, Vec3(0.1, 0.08, 0.06), cells);
  s.bodies[0].element = element;
  if (element != "hex8")
    s.bodies[0].hourglass.model = HourglassDef::Model::none;  // none to control
  Model m = build_model(s);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  const double h = 0.1 / cells[0];
  for (int i = 0; i < m.state.size(); ++i) {
    m.state.x[i] += 0.05 * h * Vec3(u(rng), u(rng), u(rng));
    m.state.v[i] = Vec3(u(rng), u(rng), u(rng));
  }
  compute_internal_forces(m, 1e-7);
  return m;
}

// Rank r's corner slots: its own elements' (and a rigid body's, which
// every rank holds), NaN elsewhere, so that a slot the exchange forgot shows.
inline void own_slots(const Model& m, const Partition& p, int r, std::vector<Vec3>& fi,
                      std::vector<Vec3>& fh) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  fi.assign(m.corner_f_int.size(), Vec3::Constant(nan));
  fh = fi;
  int global = 0;
  for (const ElementBatch& b : m.batches)
    for (int e = 0; e < b.size(); ++e, ++global) {
      const int q = p.element_rank[global];
      if (q != r && q >= 0) continue;
      for (int k = 0; k < b.npe; ++k) {
        const std::size_t s = b.corner_offset + static_cast<std::size_t>(e) * b.npe + k;
        fi[s] = m.corner_f_int[s];
        fh[s] = m.corner_f_hg[s];
      }
    }
}

// The one-process gather (elements/compute_internal_forces.cpp) of the
// slots fi, fh at `nodes`: how many components differ, bit for bit, from
// the model's own f_int and f_hg.
inline long gather_mismatches(const Model& m, const std::vector<Vec3>& fi,
                              const std::vector<Vec3>& fh, const std::vector<int>& nodes) {
  long bad = 0;
  for (int i : nodes) {
    Vec3 gi = Vec3::Zero(), gh = Vec3::Zero();
    for (int k = m.node_corner_start[i]; k < m.node_corner_start[i + 1]; ++k) {
      gi += fi[m.corner_of_node[k]];
      gh += fh[m.corner_of_node[k]];
    }
    for (int c = 0; c < 3; ++c)
      bad +=
          (std::bit_cast<std::uint64_t>(gi[c]) !=
           std::bit_cast<std::uint64_t>(m.state.f_int[i][c])) +
          (std::bit_cast<std::uint64_t>(gh[c]) != std::bit_cast<std::uint64_t>(m.state.f_hg[i][c]));
  }
  return bad;
}

}  // namespace impact::test
