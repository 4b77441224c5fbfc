// Internal forces of every element batch at x^n (DESIGN.md stage 1).
//
// One-point elements: the stress at the centroid from F = sum_I x_I (x) b0_I
// (b0 the reference uniform gradient), nodal forces f_I = sigma . dV/dx_I
// (Flanagan & Belytschko 1981, uniform strain), plus
// - bulk viscosity q = rho L (C_q L eps_v^2 - C_l c eps_v) for eps_v = div v < 0
//   (von Neumann-Richtmyer quadratic and Landshoff linear terms, in the form
//   of the LS-DYNA theory manual, "Artificial bulk viscosity"),
// - Flanagan-Belytschko hourglass forces on the base vectors
//   gamma_aI = (h_aI - (h_a . x_j) b_jI) / |h_a|, viscous f = C_v qdot gamma with
//   C_v = kappa rho c V^(2/3) / 4, or stiffness Q += C_s qdot dt with
//   C_s = kappa rho c^2 V (b:b) / 8 (FB 1981, Sec. 5; the modulus lambda + 2 mu
//   taken as rho c^2 so that any material provides it),
// - the element stable step dt_e = L / (Q + sqrt(Q^2 + c^2)),
//   Q = C_l c + C_q L |eps_v| when compressing (LS-DYNA theory manual,
//   "Time step control"), L = L_S, the distorted-element bound of
//   element_kernel.hpp (V / A_max for a rectangular hex8, A / l_max for a
//   rectangular quad4).
// The one-point hex8 runs in SIMD lanes (hex8_lanes.hpp, the same formulas
// as below), tet4 and tri3 in simplex_kernels.cpp, hex8_full in
// hex8_full.cpp; this file has quad4's and dispatches once per chunk.
//
// Materials with an equation of state (materials::has_eos) keep an internal
// energy per point, which they update from the work of the step measured
// here, per element, in the engine's own trapezoidal form (PointWork,
// materials/material.hpp; the scheme and its sources in
// materials/plasticity.cpp): before the material update each element gets
//   known  = 1/2 (dx . f_e^n - q tr G) / V0,   strain = 1/2 G / V0,
// dx = dt_{n-1/2} v^{n-1/2} the step's nodal displacements (the same as
// account_energy's), f_e^n the element's corner forces of the last pass
// (still in its corner slots, read before they are overwritten) and G the
// work conjugate of the new geometry, dx . f_e^{n+1} = (sigma - q I) : G.
// The viscosity q of such a batch is therefore computed before the update,
// with the wave speed of the last pass (Wilkins 1980 also takes the sound
// speed of the previous cycle in q); the stable step uses the new one.
// The energy lives in the material state (so a checkpoint of the batch
// arrays has it), the work only for the chunk (stack arrays below).
//
// Elements go in fixed chunks of kChunk, in parallel; each writes only its
// own per-element slots and per-corner force slots, so the result does not
// depend on the thread count. Nodes gather their corners in a fixed order.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "elements/element_kernel.hpp"
#include "model/parallel_region.hpp"
#include "elements/hex8.hpp"
#include "elements/quad4.hpp"
#include "elements/compute_internal_forces.hpp"
#include "elements/rod_forces.hpp"
#include "elements/erosion.hpp"

namespace impact {

namespace {

using namespace kernel;


// The work of the step on an element with an equation of state (the file
// comment): known and strain from dx . f_e^n (w_old), the geometry G of
// the new configuration, q and the reference volume V0.
materials::PointWork step_work(double w_old, const Vec6& G, double qv, double V0) {
  materials::PointWork w;
  w.known = 0.5 * (w_old - qv * (G[0] + G[1] + G[2])) / V0;
  w.strain = (0.5 / V0) * G;
  return w;
}

void quad4_chunk(Model& m, ElementBatch& b, int e0, int e1, double dt_prev, Coefficients q,
                 double thickness, ChunkResult& res) {
  const auto& mat = m.materials[b.material];
  const double rho0 = materials::density(mat);
  const bool axi = b.formulation == Formulation::axisymmetric;
  const bool eos = materials::has_eos(mat);
  const int n = e1 - e0;
  double da[kChunk][8];
  double area[kChunk], rbar[kChunk], divv[kChunk];
  materials::PointWork work[kChunk];  // eos only, as hex8_chunk
  double q_eos[kChunk] = {};
  const Vec3* X = m.state.x.data();
  const Vec3* V = m.state.v.data();

  for (int k = 0; k < n; ++k) {
    const int e = e0 + k;
    const int* c = &b.conn[4 * e];
    double x[4], y[4];
    gather_corners(X, c, 4, x, y);
    double* d = da[k];
    area[k] = quad4::area_gradient(x, y, d, d + 4);
    rbar[k] = 0.25 * (x[0] + x[1] + x[2] + x[3]);
    const double* g0 = &b.grad0[8 * e];
    Mat3 F = Mat3::Zero();
    double div = 0, vr = 0;
    for (int i = 0; i < 4; ++i) {
      F(0, 0) += x[i] * g0[i];
      F(0, 1) += x[i] * g0[4 + i];
      F(1, 0) += y[i] * g0[i];
      F(1, 1) += y[i] * g0[4 + i];
      const Vec3& vi = V[c[i]];
      div += vi.x() * d[i] + vi.y() * d[4 + i];
      vr += 0.25 * vi.x();
    }
    // Plane strain: F_zz = 1. Axisymmetric: the hoop stretch r / R at the
    // centroid.
    F(2, 2) = axi ? rbar[k] / b.radius0[e] : 1.0;
    b.F[e] = F;
    const bool ok = area[k] > 0 && (!axi || rbar[k] > 0);
    divv[k] = ok ? div / area[k] + (axi ? vr / rbar[k] : 0.0) : 0;
    if (!ok && res.inverted < 0 && b.live(e)) {
      res.inverted = e;
      res.inverted_volume = area[k];
    }
    if (eos && ok) {
      // As hex8_chunk, for f_I = t sigma_tot . dA/dx_I (+ the hoop term
      // 2 pi sigma_zz A / 4 on the radial component, axisymmetric).
      const Vec3* fo = &m.corner_f_int[b.corner_offset + 4 * static_cast<std::size_t>(e)];
      const double t = axi ? kTwoPi * rbar[k] : thickness;
      double w_old = 0, gxx = 0, gyy = 0, gxy = 0, sum_ux = 0;
      for (int i = 0; i < 4; ++i) {
        const Vec3 u = dt_prev * V[c[i]];
        const double ax = d[i], ay = d[4 + i];
        w_old += u.dot(fo[i]);
        gxx += u.x() * ax;
        gyy += u.y() * ay;
        gxy += u.x() * ay + u.y() * ax;
        sum_ux += u.x();
      }
      Vec6 G = Vec6::Zero();
      G[0] = t * gxx;
      G[1] = t * gyy;
      G[2] = axi ? kTwoPi * area[k] * 0.25 * sum_ux : 0.0;
      G[3] = t * gxy;
      const double Ve = area[k] * t;
      const double L = area[k] / quad4::max_edge(x, y);
      const double rho = rho0 * b.volume0[e] / Ve;
      q_eos[k] = bulk_viscosity(rho, L, b.wave_speed[e], divv[k], q);
      work[k] = step_work(w_old, G, q_eos[k], b.volume0[e]);
    }
  }

  update_material(mat, b, e0, n, dt_prev, eos ? work : nullptr);

  const double kappa = b.hourglass.coefficient;
  const auto hg_model = b.hourglass.model;
  for (int k = 0; k < n; ++k) {
    const int e = e0 + k;
    const int* c = &b.conn[4 * e];
    Vec3* fi = &m.corner_f_int[b.corner_offset + 4 * static_cast<std::size_t>(e)];
    Vec3* fh = &m.corner_f_hg[b.corner_offset + 4 * static_cast<std::size_t>(e)];
    const double A = area[k];
    if (!(A > 0) || (axi && !(rbar[k] > 0))) {
      for (int i = 0; i < 4; ++i) fi[i] = fh[i] = Vec3::Zero();
      b.dt_element[e] = 0;
      continue;
    }
    const double* d = da[k];
    double x[4], y[4];
    gather_corners(X, c, 4, x, y);
    // Out-of-plane measure: thickness, or 2 pi r for the whole revolved ring.
    const double t = axi ? kTwoPi * rbar[k] : thickness;
    const double Ve = A * t;
    const double rho = rho0 * b.volume0[e] / Ve;
    const double cs = b.wave_speed[e];
    const double L = stable_length_2d(d, d + 4, 4, A, b.mass_factor[e]);
    const double ev = divv[k];
    double qv = 0;
    if (eos) {
      record_step(L, cs, ev, q, b, e, res);
      qv = q_eos[k];
    } else {
      qv = bulk_viscosity_and_step(rho, L, cs, ev, q, b, e, res);
    }
    const Vec6& s = b.stress[e];
    const double sxx = s[0] - qv, syy = s[1] - qv, szz = s[2] - qv, sxy = s[3];
    // f_I = t (sigma . dA/dx_I); axisymmetric adds the hoop term
    // 2 pi sigma_tt A N_I(0) on the radial component, N_I(0) = 1/4
    // (one-point volume-weighted axisymmetric element).
    for (int i = 0; i < 4; ++i) {
      const double ax = d[i], ay = d[4 + i];
      double fx = t * (sxx * ax + sxy * ay);
      const double fy = t * (sxy * ax + syy * ay);
      if (axi) fx += kTwoPi * szz * A * 0.25;
      fi[i] = Vec3(fx, fy, 0);
    }
    if (hg_model == HourglassDef::Model::none || kappa == 0) {
      for (int i = 0; i < 4; ++i) fh[i] = Vec3::Zero();
      continue;
    }
    const auto& h = quad4::kHourglass;
    double hx = 0, hy = 0;
    for (int i = 0; i < 4; ++i) {
      hx += h[i] * x[i];
      hy += h[i] * y[i];
    }
    double gamma[4];
    for (int i = 0; i < 4; ++i) gamma[i] = 0.5 * (h[i] - (hx * d[i] + hy * d[4 + i]) / A);
    double qx = 0, qy = 0;
    for (int i = 0; i < 4; ++i) {
      qx += gamma[i] * V[c[i]].x();
      qy += gamma[i] * V[c[i]].y();
    }
    double Qx, Qy;
    if (hg_model == HourglassDef::Model::viscous) {
      // The 2D reduction of the 3D C_v for an element extruded by t:
      // C_v = kappa rho c sqrt(A) t.
      const double cv = kappa * rho * cs * std::sqrt(A) * t;
      Qx = cv * qx;
      Qy = cv * qy;
    } else {
      double bb = 0;
      for (int i = 0; i < 8; ++i) bb += d[i] * d[i];
      bb /= A * A;
      const double cstiff = kappa * rho * cs * cs * Ve * bb / 4.0;
      double* hq = &b.hg_force[2 * static_cast<std::size_t>(e)];
      hq[0] += cstiff * qx * dt_prev;
      hq[1] += cstiff * qy * dt_prev;
      Qx = hq[0];
      Qy = hq[1];
    }
    for (int i = 0; i < 4; ++i) fh[i] = Vec3(gamma[i] * Qx, gamma[i] * Qy, 0);
  }
}

}  // namespace

namespace {
std::atomic<Hex8Kernel> g_hex8_kernel{Hex8Kernel::automatic};

using Hex8Chunk = void (*)(Model&, ElementBatch&, int, int, double, Coefficients, ChunkResult&);
Hex8Chunk hex8_kernel() {
  switch (g_hex8_kernel.load(std::memory_order_relaxed)) {
    case Hex8Kernel::scalar:
      return hex8_chunk_scalar;
    case Hex8Kernel::portable:
      return hex8_chunk_portable;
    case Hex8Kernel::automatic:
    case Hex8Kernel::avx2:
      break;
  }
  return avx2_supported() ? hex8_chunk_avx2 : hex8_chunk_portable;
}
}  // namespace

bool kernel::avx2_supported() {
  static const bool yes = __builtin_cpu_supports("avx2");
  return yes;
}

void set_hex8_kernel(Hex8Kernel k) { g_hex8_kernel.store(k, std::memory_order_relaxed); }

const char* hex8_kernel_name() {
  const Hex8Chunk k = hex8_kernel();
  return k == hex8_chunk_scalar ? "scalar" : (k == hex8_chunk_avx2 ? "avx2" : "portable");
}

ElementCheck compute_internal_forces(Model& m, double dt_prev, ElementWorkspace& ws) {
  const Hex8Chunk hex8 = hex8_kernel();
  const Coefficients q{m.def.bulk_viscosity.linear, m.def.bulk_viscosity.quadratic};
  const double thickness = m.def.thickness;
  ElementCheck out;
  out.dt_min = std::numeric_limits<double>::infinity();
  for (int bi = 0; bi < static_cast<int>(m.batches.size()); ++bi) {
    ElementBatch& b = m.batches[bi];
    if (b.rigid) continue;  // a rigid body's mesh: no stress, no step (its corners stay 0)
    const int n = b.size();
    const int chunks = (n + kChunk - 1) / kChunk;
    std::vector<ChunkResult>& res = ws.chunks;
    res.assign(chunks, ChunkResult{});  // keeps its capacity
    {
      const ParallelRegion timed;  // model/parallel_region.hpp
      tbb::parallel_for(0, chunks, [&](int ci) {
        const int e0 = ci * kChunk, e1 = std::min(n, e0 + kChunk);
        switch (b.type) {
          case ElementType::hex8:
            if (b.points == 1)
              hex8(m, b, e0, e1, dt_prev, q, res[ci]);
            else
              hex8_full_chunk(m, b, e0, e1, dt_prev, q, res[ci]);
            break;
          case ElementType::quad4: quad4_chunk(m, b, e0, e1, dt_prev, q, thickness, res[ci]); break;
          case ElementType::tet4: tet4_chunk(m, b, e0, e1, dt_prev, q, res[ci]); break;
          case ElementType::tri3: tri3_chunk(m, b, e0, e1, dt_prev, q, thickness, res[ci]); break;
        }
        if (b.erodes()) erode_chunk(m, b, e0, e1, dt_prev, res[ci]);  // elements/erosion.hpp
      });
    }
    // Serial reduction in chunk order: the same answer for any thread count.
    for (const ChunkResult& r : res) {
      out.eroded += r.eroded;
      if (r.dt_min < out.dt_min) {
        out.dt_min = r.dt_min;
        out.dt_batch = bi;
        out.dt_element = r.dt_element;
      }
      if (r.inverted >= 0 && out.inverted_batch < 0) {
        out.inverted_batch = bi;
        out.inverted_element = r.inverted;
        out.inverted_volume = r.inverted_volume;
      }
    }
  }
  if (ws.before_gather) ws.before_gather(m);
  // Gather: each node sums its corners in the fixed CSR order.
  const int nn = m.state.size();
  {
    const ParallelRegion timed;  // model/parallel_region.hpp
    tbb::parallel_for(tbb::blocked_range<int>(0, nn, 1024), [&](const tbb::blocked_range<int>& r) {
      for (int i = r.begin(); i < r.end(); ++i) {
        Vec3 fi = Vec3::Zero(), fh = Vec3::Zero();
        for (int k = m.node_corner_start[i]; k < m.node_corner_start[i + 1]; ++k) {
          const std::size_t s = m.corner_of_node[k];
          fi += m.corner_f_int[s];
          fh += m.corner_f_hg[s];
        }
        m.state.f_int[i] = fi;
        m.state.f_hg[i] = fh;
      }
    });
  }
  if (!m.rods.empty()) rod_internal_forces(m, out);  // elements/rod_forces.hpp
  return out;
}

}  // namespace impact
