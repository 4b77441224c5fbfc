// Reference geometry and lumped masses of the element batches (uniform
// gradients, volumes, the stable step's mass factors, Gauss-point Jacobians
// of hex8_full), per family.
#include "elements/reference_geometry.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "elements/element_kernel.hpp"
#include "elements/hex8.hpp"
#include "elements/quad4.hpp"
#include "elements/simplex.hpp"
#include "model/parallel_fill.hpp"

namespace impact {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

// Reference geometry and mass of one batch; node masses accumulate in `mass`.
// Lumped masses are row sums of the consistent mass, rho int N_I dV: hex8
// and quad4 by 2x2(x2) Gauss (exact), tet4 V / 4, tri3 A / 3 per node;
// axisymmetric 2 pi int N_I r dA (the whole ring), as quad4.
void init_batch(Model& m, ElementBatch& b, double rho, std::vector<double>& mass) {
  const int n = b.size();
  const int npe = b.npe;
  const int dim = is_planar(b.type) ? 2 : 3;
  const std::size_t pts = static_cast<std::size_t>(n) * b.points;
  const bool axi = b.formulation == Formulation::axisymmetric;
  b.grad0.assign(static_cast<std::size_t>(n) * npe * dim, 0.0);
  b.volume0.assign(n, 0.0);
  b.mass_factor.assign(n, 0.0);
  if (axi) b.radius0.assign(n, 0.0);
  parallel_assign(b.F, pts, Mat3(Mat3::Identity()));
  parallel_assign(b.stress, pts, Vec6(Vec6::Zero()));
  // The first force pass sets it; a material with an equation of state
  // reads it before its update (the bulk viscosity, compute_internal_forces).
  b.wave_speed.assign(pts, materials::reference_wave_speed(m.materials[b.material]));
  b.state.assign(pts * materials::state_size(m.materials[b.material]), 0.0);
  // The stiffness form's generalised hourglass forces, the only state of the
  // hourglass control: none for the viscous form (96 bytes a hex8 saved on
  // the default element: tests/bench/README.md, "Memory").
  const bool stiffness = b.points == 1 && b.hourglass.model == HourglassDef::Model::stiffness;
  const int hg = stiffness ? hourglass_state_size(b.type) : 0;
  b.hg_force.assign(static_cast<std::size_t>(n) * hg, 0.0);
  b.dt_element.assign(n, 0.0);
  if (b.points > 1)
    b.point_ref.assign(pts * 10, 0.0);
  else
    b.point_ref.clear();
  const auto& X = m.info.X;
  // Element by element in parallel (each writes its own slots), the corner
  // weights kept in `weights`; then, serially in element order, the first
  // faulty element is refused (the same one for any thread count) and the
  // nodes' masses summed (the same sums as the one serial loop of before).
  // On a 1M-element box this loop was a quarter of the start (perf).
  std::vector<double> weights(static_cast<std::size_t>(n) * npe);
  enum Fault : std::uint8_t { kNone, kNoCornerMass, kNoVolume };
  std::vector<std::uint8_t> fault(static_cast<std::size_t>(n), kNone);
  tbb::parallel_for(tbb::blocked_range<int>(0, n, 1024), [&](const tbb::blocked_range<int>& range) {
    for (int e = range.begin(); e < range.end(); ++e) {
      const int* c = &b.conn[static_cast<std::size_t>(npe) * e];
      double x[8], y[8], z[8];
      kernel::gather_corners(X.data(), c, npe, x, y, z);
      double vol = 0;
      double w[8] = {};
      double* g = &b.grad0[static_cast<std::size_t>(npe) * dim * e];
      const int ng = npe * dim;
      switch (b.type) {
        case ElementType::hex8: {
          vol = hex8::volume_gradient(x, y, z, g, g + 8, g + 16);
          hex8::mass_weights(x, y, z, w);
          if (b.points > 1)
            for (int q = 0; q < b.points; ++q) {
              const Mat3 J0 = kernel::hex8_gauss_jacobian(x, y, z, q);
              const double det = J0.determinant();
              if (!(det > 0)) vol = -1;  // refused below
              double* r = &b.point_ref[10 * (static_cast<std::size_t>(e) * b.points + q)];
              Eigen::Map<Mat3> inv0(r);
              inv0 = det > 0 ? Mat3(J0.inverse()) : Mat3::Identity();
              r[9] = det;
            }
          break;
        }
        case ElementType::tet4:
          vol = tet4::volume_gradient(x, y, z, g, g + 4, g + 8);
          for (int i = 0; i < 4; ++i) w[i] = 0.25 * vol;
          break;
        case ElementType::quad4:
        case ElementType::tri3: {
          const bool quad = b.type == ElementType::quad4;
          const double area =
              quad ? quad4::area_gradient(x, y, g, g + 4) : tri3::area_gradient(x, y, g, g + 3);
          double wa[4] = {}, wr[4] = {};
          if (quad) {
            quad4::mass_weights(x, y, wa, wr);
          } else {
            for (int i = 0; i < 3; ++i) wa[i] = area / 3.0;
            tri3::ring_weights(x, area, wr);
          }
          // The same expressions as the kernels' current centroid radius.
          const double rbar =
              quad ? 0.25 * (x[0] + x[1] + x[2] + x[3]) : (1.0 / 3.0) * (x[0] + x[1] + x[2]);
          // The stable-step mass factor on the section's own weights, for
          // both formulations (element_kernel.hpp, stable_length_2d).
          double wmin = wa[0];
          for (int i = 1; i < npe; ++i) wmin = std::min(wmin, wa[i]);
          b.mass_factor[e] = area / wmin;
          if (axi) {
            b.radius0[e] = rbar;
            vol = kTwoPi * rbar * area;
            for (int i = 0; i < npe; ++i) w[i] = kTwoPi * wr[i];
            if (!(rbar > 0)) vol = -1;
          } else {
            vol = m.def.thickness * area;
            for (int i = 0; i < npe; ++i) w[i] = m.def.thickness * wa[i];
          }
          if (area > 0)
            for (int k = 0; k < ng; ++k) g[k] /= area;
          break;
        }
      }
      if (dim == 3) {
        if (vol > 0)
          for (int k = 0; k < ng; ++k) g[k] /= vol;
        double wmin = w[0];
        for (int i = 1; i < npe; ++i) wmin = std::min(wmin, w[i]);
        b.mass_factor[e] = wmin > 0 ? vol / wmin : 0;
        // int N_I dV <= 0: a hex so distorted that a corner has no mass
        // share (and the stable-step bound none to work with).
        if (vol > 0 && !(wmin > 0)) fault[e] = kNoCornerMass;
      }
      if (fault[e] == kNone && !(vol > 0)) fault[e] = kNoVolume;
      b.volume0[e] = vol;
      for (int i = 0; i < npe; ++i) weights[static_cast<std::size_t>(npe) * e + i] = w[i];
    }
  });
  for (int e = 0; e < n; ++e) {
    if (fault[e] == kNone) continue;
    const BodyDef& bd = m.def.bodies[m.bodies[b.body].def_index];
    if (fault[e] == kNoCornerMass)
      throw SceneError(bd.mesh.where, "element " + std::to_string(e) + " of body '" + bd.name +
                                          "' is too distorted: a corner's lumped mass int N_I dV "
                                          "is not positive in the reference mesh");
    throw SceneError(bd.mesh.where, "element " + std::to_string(e) + " of body '" + bd.name +
                                        "' has a non-positive volume in the reference mesh" +
                                        (axi ? " (axisymmetric meshes need x >= 0)" : ""));
  }
  for (int e = 0; e < n; ++e) {
    const int* c = &b.conn[static_cast<std::size_t>(npe) * e];
    for (int i = 0; i < npe; ++i)
      mass[c[i]] += rho * weights[static_cast<std::size_t>(npe) * e + i];
  }
}

}  // namespace

void init_reference(Model& m) {
  const int nodes = m.state.size();
  std::vector<double> mass(nodes, 0.0);
  for (auto& b : m.batches) init_batch(m, b, materials::density(m.materials[b.material]), mass);
  tbb::parallel_for(tbb::blocked_range<int>(0, nodes, 8192), [&](const tbb::blocked_range<int>& r) {
    for (int i = r.begin(); i < r.end(); ++i) {
      m.state.mass[i] = mass[i];
      m.state.inv_mass[i] = mass[i] > 0 ? 1.0 / mass[i] : 0.0;
      m.state.x[i] = m.info.X[i];
    }
  });
}

}  // namespace impact
