// Finite-strain J2 plasticity by the exponential-map radial return.
//
// Model and algorithm: Simo, "Algorithms for static and dynamic
// multiplicative plasticity that preserve the classical return mapping
// schemes of the infinitesimal theory", CMAME 99 (1992) 61-112 (also
// Simo & Hughes, Computational Inelasticity, 1998, Ch. 9; de Souza Neto,
// Peric & Owen, Computational Methods for Plasticity, 2008, Ch. 14).
// Per point and step, with F at t^{n+1} and C_p^-1 from the state:
//   1. b_e^tr = F C_p^-1 F^T = sum_a x_a n_a n_a^T,  eps_a^tr = 1/2 ln x_a
//   2. Hencky elasticity in principal logarithmic strains:
//        tau_a^tr = lambda tr(eps^tr) + 2 mu eps_a^tr,
//        s_a^tr = 2 mu dev(eps^tr)_a,  q^tr = sqrt(3/2 s^tr : s^tr)
//   3. if q^tr > sigma_y(eps_p^n): find d eps_p >= 0 with
//        q^tr - 3 mu d eps_p = sigma_y(eps_p^n + d eps_p, ...)
//      (linear hardening: d eps_p = (q^tr - sigma_y^n) / (3 mu + H), the
//      closed form; Johnson-Cook: safeguarded scalar Newton), then
//        eps_a = tr(eps^tr)/3 + (1 - 3 mu d eps_p / q^tr) dev(eps^tr)_a
//      which is eps^tr - d eps_p (3/2) s / q: backward Euler in the log
//      strains, exactly the small-strain radial return (Simo & Hughes Ch. 3).
//   4. tau_a = lambda tr(eps) + 2 mu eps_a, sigma = sum_a tau_a / J n_a n_a^T
//   5. b_e = sum_a exp(2 eps_a) n_a n_a^T, C_p^-1(n+1) = F^-1 b_e F^-T.
// The return is deviatoric, so det b_e = det b_e^tr and det C_p^-1 stays 1
// (plastic incompressibility, kept to rounding by the exponential map).
// Objectivity: F -> Q F gives b_e^tr -> Q b_e^tr Q^T and leaves C_p^-1
// unchanged, so sigma -> Q sigma Q^T at any rotation, history included.
// For proportional loading along fixed principal axes the log strains add,
// eps = eps_e + eps_p, and the return above is the exact solution of the
// rate equations for linear hardening, whatever the step (the tests use it).
//
// Why C_p^-1 (6 doubles) and not F_n and b_e^n (15): C_p^-1 gives the trial
// state from F alone (the step's f = F F_n^-1 never appears), a purely
// elastic history is exactly hyperelastic (C_p^-1 is not touched in an
// elastic step, so there is no drift from re-integrating it), and the
// all-zero state (C_p^-1 - I = 0) is the virgin state that the engine
// allocates. Stored as C_p^-1 - I, with b_e^tr - I = F (C_p^-1 - I) F^T +
// (F F^T - I), so small strains keep their accuracy (see kinematics.hpp).
//
// Plastic work per unit reference volume: W_p += sigma_y^{n+1} d eps_p, the
// dissipation tau^{n+1} : d eps_p^tensor of the backward-Euler step. The
// engine's trapezoidal force work differs from elastic energy + W_p by
// O(H d eps_p^2) per step. Johnson-Cook heating uses the same increment, so
// T - T_room = taylor_quinney W_p / (rho0 c_p).
//
// Wave speed: the Hencky acoustic-tensor bound (wave_speed.hpp, the function
// Elastic uses) at the elastic left stretch b_e (same J, since det b_e =
// det b). The elastic-plastic tangent is softer than the elastic one, so the
// bound stays an upper bound on the fastest plane wave.
//
// With an equation of state (eos.hpp), step 4 keeps the deviator only,
// s_a = 2 mu dev(eps)_a / J, and the pressure is p = P(eta) + Gamma0 E^{n+1}
// with eta = 1 - J. The internal energy follows the work of the step that
// the engine measures (PointWork, material.hpp), the total stress with the
// bulk viscosity q included: in a shock it is the work of q that puts the
// material on its Hugoniot (von Neumann & Richtmyer 1950; Wilkins, J.
// Comput. Phys. 36 (1980) 281-303; Benson, CMAME 99 (1992) 235-394, Sec. 3
// and 6), so E must see it. The increment is the engine's own trapezoid,
//   E^{n+1} = E^n + known + (s^{n+1} - p^{n+1} I) : strain,
// the element's share of 1/2 dx . (f^n + f^{n+1}), so that the sum of V0 E
// over the elements is the `internal` energy of history.csv to rounding
// and the global balance is untouched by the EOS. p^{n+1} depends on
// E^{n+1} linearly, so the new pressure is taken implicitly in the p dV
// term, as in Wilkins' (1964, 1980) energy equation, by one division:
//   E^{n+1} = (E^n + known + s^{n+1} : strain - P tr(strain))
//             / (1 + Gamma0 tr(strain)),
// tr(strain) ~ dV / (2 V0) (a fraction of a percent per step at CFL <= 1,
// so the denominator is near 1). The explicit alternative (p^n in the p dV
// term) was rejected: its error is first order in the step, Gamma0 p dV^2,
// and it is not the work the engine counts. The wave speed is
// hencky_shear_wave_speed_bound with beta = rho c_b^2 - 2 mu / (3J),
// rho c_b^2 = J (dP/deta + Gamma0 p) the isentropic bulk modulus (eos.hpp).
#include "plasticity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "kinematics.hpp"
#include "lanes.hpp"
#include "parameters.hpp"
#include "sym_eigen.hpp"
#include "wave_speed.hpp"

namespace impact::materials {

namespace {

struct Elasticity {
  double rho, lambda, mu;
};

// The result of a return: the plastic increment (0: elastic) and the flow
// stress at the end of the step.
struct Flow {
  double deps = 0, sigma_y = 0;
};

// Linear isotropic hardening: the return has a closed form.
struct LinearHardening {
  double yield, hardening;
  Flow solve(double q_tr, double three_mu, const double* s, double /*dt*/) const {
    const double eps_n = s[J2Plasticity::kEquivalentPlasticStrain];
    const double sy_n = yield + hardening * eps_n;
    if (!(q_tr > sy_n)) return {};
    // q_tr - 3 mu x = yield + H (eps_n + x)  (Simo & Hughes Ch. 3)
    const double x = (q_tr - sy_n) / (three_mu + hardening);
    return {x, yield + hardening * (eps_n + x)};
  }
  void commit(double* s, const Flow& f) const {
    s[J2Plasticity::kEquivalentPlasticStrain] += f.deps;
    s[J2Plasticity::kPlasticWork] += f.sigma_y * f.deps;
  }
};

// Johnson-Cook: scalar Newton on g(x) = q_tr - 3 mu x - sigma_y(eps_n + x,
// x / dt, T_n). The temperature is that at the start of the step (the
// isothermal split: heating follows the mechanical step; the change of T
// within one explicit step is tiny), so g depends on x alone.
struct JohnsonCookFlow {
  const JohnsonCookParams& p;
  double rho_cp;  // rho0 c_p

  // sigma_y and d sigma_y / dx at x = d eps_p.
  void flow(double eps, double x, double rate_scale, double thermal, double& sy,
            double& dsy) const {
    const double hard = p.A + p.B * std::pow(eps, p.n);
    const double dhard = eps > 0 ? p.n * p.B * std::pow(eps, p.n - 1.0)
                                 : (p.n < 1.0 && p.B > 0 ? std::numeric_limits<double>::infinity()
                                                         : (p.n == 1.0 ? p.B : 0.0));
    // rate / rate0 = x * rate_scale; rate_scale = 0 when dt <= 0.
    const double r = x * rate_scale;
    const double rate = r > 1.0 ? 1.0 + p.C * std::log(r) : 1.0;
    const double drate = r > 1.0 ? p.C / x : 0.0;
    sy = hard * rate * thermal;
    dsy = (dhard * rate + hard * drate) * thermal;
  }

  Flow solve(double q_tr, double three_mu, const double* s, double dt) const {
    const double eps_n = s[JohnsonCook::kEquivalentPlasticStrain];
    const double t_star = std::clamp(
        s[JohnsonCook::kTemperatureRise] / (p.melt_temperature - p.room_temperature), 0.0, 1.0);
    const double thermal = 1.0 - std::pow(t_star, p.m);
    const double rate_scale = dt > 0 ? 1.0 / (dt * p.reference_strain_rate) : 0.0;
    // At x = 0 the rate factor is 1 (max(rate / rate0, 1)).
    const double sy0 = (p.A + p.B * std::pow(eps_n, p.n)) * thermal;
    if (!(q_tr > sy0)) return {};
    // g is decreasing in x (sigma_y does not decrease with eps_p or rate) and
    // g(0) > 0; g(hi) <= 0 at hi = (q_tr - sigma_y(0)) / 3 mu, the perfectly
    // plastic increment, since sigma_y(hi) >= sigma_y(0). So the root is in
    // (0, hi]; Newton, falling back to bisection when a step leaves the
    // bracket (the n < 1 and log-rate terms have infinite slope at 0). It
    // starts from the root with the hardening slope frozen at eps_n, in the
    // bracket (the slope is >= 0), or from hi where that slope is infinite
    // (eps_n = 0, n < 1). About 5 iterations per plastic point (measured).
    double lo = 0.0, hi = (q_tr - sy0) / three_mu;
    double sy = 0.0, dsy = 0.0;
    flow(eps_n, 0.0, 0.0, thermal, sy, dsy);
    double x = std::isfinite(dsy) ? (q_tr - sy0) / (three_mu + dsy) : hi;
    for (int it = 0; it < 200; ++it) {
      flow(eps_n + x, x, rate_scale, thermal, sy, dsy);
      const double g = q_tr - three_mu * x - sy;
      // The rounding of g is a few 1e-16 q_tr: below 1e-15 q_tr the stress
      // q_tr - 3 mu x is as accurate as it can be made.
      if (std::abs(g) <= 1e-15 * q_tr) break;
      if (g > 0)
        lo = x;
      else
        hi = x;
      double next = x + g / (three_mu + dsy);
      if (!(next > lo && next < hi) && std::abs(next - x) > 4e-16 * x) next = 0.5 * (lo + hi);
      // Converged when the step is at the rounding of x (quadratic
      // convergence: the previous step was ~1e-8 relative), or the bracket
      // has closed.
      const bool done = std::abs(next - x) <= 4e-16 * x || hi - lo <= 4e-16 * hi;
      x = next;
      if (done) {
        flow(eps_n + x, x, rate_scale, thermal, sy, dsy);
        break;
      }
    }
    return {x, sy};
  }
  void commit(double* s, const Flow& f) const {
    const double w = f.sigma_y * f.deps;
    s[JohnsonCook::kEquivalentPlasticStrain] += f.deps;
    s[JohnsonCook::kPlasticWork] += w;
    s[JohnsonCook::kTemperatureRise] += p.taylor_quinney * w / rho_cp;
  }
};

inline double det3(const Mat3& F) {
  return F(0, 0) * (F(1, 1) * F(2, 2) - F(1, 2) * F(2, 1)) -
         F(0, 1) * (F(1, 0) * F(2, 2) - F(1, 2) * F(2, 0)) +
         F(0, 2) * (F(1, 0) * F(2, 1) - F(1, 1) * F(2, 0));
}

// F^-1 = adj(F) / J.
inline Mat3 inverse(const Mat3& F, double j) {
  Mat3 G;
  G(0, 0) = F(1, 1) * F(2, 2) - F(1, 2) * F(2, 1);
  G(0, 1) = F(0, 2) * F(2, 1) - F(0, 1) * F(2, 2);
  G(0, 2) = F(0, 1) * F(1, 2) - F(0, 2) * F(1, 1);
  G(1, 0) = F(1, 2) * F(2, 0) - F(1, 0) * F(2, 2);
  G(1, 1) = F(0, 0) * F(2, 2) - F(0, 2) * F(2, 0);
  G(1, 2) = F(0, 2) * F(1, 0) - F(0, 0) * F(1, 2);
  G(2, 0) = F(1, 0) * F(2, 1) - F(1, 1) * F(2, 0);
  G(2, 1) = F(0, 1) * F(2, 0) - F(0, 0) * F(2, 1);
  G(2, 2) = F(0, 0) * F(1, 1) - F(0, 1) * F(1, 0);
  return G / j;
}

// The update shared by both models (steps 1-5 above), kLanes points at a time
// for the eigen-solver (detail::for_each_principal, as Elastic). kEos: the
// pressure from `eos` and the internal energy in state slot `ie` (the file
// comment); the choice is made once per span (update), not per point.
template <bool kEos, class Hardening>
void radial_return(const char* model, const Elasticity& el, const Hardening& hard, int ss,
                   const MieGruneisen* eos, int ie, const PointSpan& pts) {
  detail::check_span_sizes(model, pts);
  const std::size_t n = pts.F.size();
  if (pts.state.size() != n * static_cast<std::size_t>(ss))
    throw std::invalid_argument(std::string(model) + "::update: state has " +
                                std::to_string(pts.state.size()) + " doubles, expected " +
                                std::to_string(n * static_cast<std::size_t>(ss)));
  if (kEos && pts.work.size() != n)
    throw std::invalid_argument(std::string(model) + "::update: with an eos, work has " +
                                std::to_string(pts.work.size()) + " entries, expected " +
                                std::to_string(n));
  const double lambda = el.lambda, mu = el.mu, bulk = el.lambda + 2.0 / 3.0 * el.mu;
  detail::for_each_principal(
      pts,
      [&](std::size_t i, const detail::LeftStretch& ls, double(&a)[6]) {
        // b_e^tr - I = F (C_p^-1 - I) F^T + (F F^T - I)
        const Mat3& F = pts.F[i];
        const double* s = pts.state.data() + i * ss;
        Vec6 dv;
        dv << s[0], s[1], s[2], s[3], s[4], s[5];
        const Mat3 T = F * from_voigt(dv) * F.transpose();
        a[0] = T(0, 0) + ls.a[0];
        a[1] = T(1, 1) + ls.a[1];
        a[2] = T(2, 2) + ls.a[2];
        a[3] = T(0, 1) + ls.a[3];
        a[4] = T(1, 2) + ls.a[4];
        a[5] = T(0, 2) + ls.a[5];
      },
      [&](std::size_t i, const detail::SymEigenLanes& e, int l, const detail::LeftStretch& ls,
          const double(&d_tr)[3], Vec6& out, double& c) {
        double* s = pts.state.data() + i * ss;
        const double j = 1.0 + ls.jm1;
        double d[3] = {d_tr[0], d_tr[1], d_tr[2]};
        double h[3] = {0.5 * std::log1p(d[0]), 0.5 * std::log1p(d[1]), 0.5 * std::log1p(d[2])};
        const double tr = h[0] + h[1] + h[2];
        const double dev[3] = {h[0] - tr / 3.0, h[1] - tr / 3.0, h[2] - tr / 3.0};
        const double q_tr =
            2.0 * mu * std::sqrt(1.5 * (dev[0] * dev[0] + dev[1] * dev[1] + dev[2] * dev[2]));
        const Flow f = hard.solve(q_tr, 3.0 * mu, s, pts.dt);
        if (f.deps > 0) {
          const double scale = 1.0 - 3.0 * mu * f.deps / q_tr;
          for (int k = 0; k < 3; ++k) {
            h[k] = tr / 3.0 + scale * dev[k];
            d[k] = std::expm1(2.0 * h[k]);
          }
          // C_p^-1 - I = F^-1 (b_e - b) F^-T, with b_e - b = (b_e - I) - (b - I).
          Vec6 m = detail::from_principal(e, l, d);
          for (int k = 0; k < 6; ++k) m[k] -= ls.a[k];
          const Mat3 G = inverse(pts.F[i], j);
          const Vec6 dn = to_voigt(G * from_voigt(m) * G.transpose());
          for (int k = 0; k < 6; ++k) s[k] = dn[k];
          hard.commit(s, f);
        }
        if constexpr (!kEos) {
          // Same expression as Elastic, so an elastic state gives its stress bitwise.
          const double lam_tr = lambda * (h[0] + h[1] + h[2]);
          const double sig[3] = {(lam_tr + 2.0 * mu * h[0]) / j, (lam_tr + 2.0 * mu * h[1]) / j,
                                 (lam_tr + 2.0 * mu * h[2]) / j};
          out = detail::from_principal(e, l, sig);
          c = detail::hencky_wave_speed_bound(bulk, mu, el.rho, j, d, h);
        } else {
          // The deviator of step 4, the pressure of the equation of state.
          const double tr_h = h[0] + h[1] + h[2];
          const double sdev[3] = {2.0 * mu * (h[0] - tr_h / 3.0) / j,
                                  2.0 * mu * (h[1] - tr_h / 3.0) / j,
                                  2.0 * mu * (h[2] - tr_h / 3.0) / j};
          const Vec6 sd = detail::from_principal(e, l, sdev);
          const PointWork& w = pts.work[i];
          const double tr_w = w.strain[0] + w.strain[1] + w.strain[2];
          const double gamma0 = eos->params().gamma0;
          const MieGruneisen::Reference ref = eos->reference(-ls.jm1);  // eta = 1 - J
          const double den = 1.0 + gamma0 * tr_w;
          const double e_new = (s[ie] + w.known + sd.dot(w.strain) - ref.p * tr_w) / den;
          const double p = ref.p + gamma0 * e_new;
          if (!(den > 0) || !std::isfinite(p)) {  // past the limiting compression
            detail::set_nan(out, c);
            return;
          }
          s[ie] = e_new;
          out = sd;
          for (int k = 0; k < 3; ++k) out[k] -= p;
          const double rho_cb2 = j * (ref.dp + gamma0 * p);
          c = detail::hencky_shear_wave_speed_bound(rho_cb2 - 2.0 / 3.0 * mu / j, mu, el.rho, j, d,
                                                    h);
        }
      });
}

// The hypoelastic formulation (PlasticFormulation::hypoelastic,
// plasticity.hpp), per point and step, with F0 = F^n (from the state) and
// F1 = F^{n+1}:
//   1. G = (F1 - F0) Fm^-1, Fm = (F0 + F1) / 2: the gradient of the step's
//      displacement on the mid-step configuration, d eps = sym G,
//      omega = skew G (the central-difference strain increment, second
//      order in the step);
//   2. R = (I - omega / 2)^-1 (I + omega / 2), an exact rotation, and
//      sigma_r = R sigma^n R^T (Hughes & Winget, IJNME 15 (1980) 1862-1867,
//      eq. 24-27: an incrementally objective integration of the Jaumann
//      rate; a rigid rotation of any size leaves |sigma| unchanged);
//   3. trial sigma_r + lambda tr(d eps) I + 2 mu d eps, and the radial
//      return of the small-strain theory on it (Simo & Hughes 1998, Box 3.1;
//      the same Hardening::solve as the finite-strain return, on the von
//      Mises stress of the Cauchy trial): s = s_tr (1 - 3 mu d eps_p / q_tr).
// The wave speed: the acoustic tensor of the rate form is the elastic one,
// (lambda + 2 mu) / rho on its fastest wave, plus stress terms (the
// Jaumann correction and the initial-stress term) each bounded by the
// largest principal |sigma|, which is below the Frobenius norm |sigma|:
//   c^2 = (lambda + 2 mu + 2 |sigma|) / rho,  rho = rho0 / J,
// an upper bound (for copper at 400 MPa it is 0.2% above the elastic speed).
// Steps 1-3 (the trial stress) for four points at once, lane l of each
// array the point l (lanes.hpp): F^n - I (h0, row-major), F^{n+1} - I (h1)
// and sigma^n (s, Voigt) in, the trial stress t (Voigt) out. Built for the
// default target and AVX2 (target_clones); every lane does the scalar
// operations in the scalar order, so a point's trial is bitwise the same
// in any lane and on either build (the Taylor bar's history byte-identical
// to the point-by-point code's). Measured with perf on the 3D Taylor bar,
// 1 thread: the update's samples 1,167 -> 753 (-35%).
struct HypoTrial {
  double h0[9][4], h1[9][4], s[6][4];
  double t[6][4];
};

IMPACT_AVX2_CLONES void hypoelastic_trial(HypoTrial& h,
                                                                         double lambda,
                                                                         double mu) {
  using detail::ld;
  using detail::v4;
  v4 dF[9], fm[9];
  for (int k = 0; k < 9; ++k) {
    const v4 a = ld(h.h0[k]), b = ld(h.h1[k]);
    dF[k] = b - a;
    fm[k] = 0.5 * (a + b);
  }
  fm[0] += 1.0;
  fm[4] += 1.0;
  fm[8] += 1.0;
  // Fm^-1 = adj(Fm) / det Fm.
  const v4 a00 = fm[4] * fm[8] - fm[5] * fm[7], a01 = fm[2] * fm[7] - fm[1] * fm[8],
           a02 = fm[1] * fm[5] - fm[2] * fm[4];
  const v4 a10 = fm[5] * fm[6] - fm[3] * fm[8], a11 = fm[0] * fm[8] - fm[2] * fm[6],
           a12 = fm[2] * fm[3] - fm[0] * fm[5];
  const v4 a20 = fm[3] * fm[7] - fm[4] * fm[6], a21 = fm[1] * fm[6] - fm[0] * fm[7],
           a22 = fm[0] * fm[4] - fm[1] * fm[3];
  const v4 inv_det = 1.0 / (fm[0] * a00 + fm[1] * a10 + fm[2] * a20);
  const v4 inv[9] = {a00 * inv_det, a01 * inv_det, a02 * inv_det, a10 * inv_det, a11 * inv_det,
                     a12 * inv_det, a20 * inv_det, a21 * inv_det, a22 * inv_det};
  v4 G[9];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      G[3 * r + c] = dF[3 * r] * inv[c] + dF[3 * r + 1] * inv[3 + c] + dF[3 * r + 2] * inv[6 + c];
  // omega / 2 as the vector w (omega x = w x x), and R by the Cayley form
  // of (I - W)^-1 (I + W): R = I + 2 / (1 + |w|^2) (W + W^2), with
  // W = [0 -wz wy; wz 0 -wx; -wy wx 0] and W^2 = w w^T - |w|^2 I.
  const v4 wx = 0.25 * (G[7] - G[5]), wy = 0.25 * (G[2] - G[6]), wz = 0.25 * (G[3] - G[1]);
  const v4 f = 2.0 / (1.0 + wx * wx + wy * wy + wz * wz);
  const v4 ww = wx * wx + wy * wy + wz * wz;
  const v4 R[9] = {1.0 + f * (wx * wx - ww), f * (wx * wy - wz),       f * (wx * wz + wy),
                   f * (wy * wx + wz),       1.0 + f * (wy * wy - ww), f * (wy * wz - wx),
                   f * (wz * wx - wy),       f * (wz * wy + wx),       1.0 + f * (wz * wz - ww)};
  const v4 s0 = ld(h.s[0]), s1 = ld(h.s[1]), s2 = ld(h.s[2]), s3 = ld(h.s[3]), s4 = ld(h.s[4]),
           s5 = ld(h.s[5]);
  const v4 S[9] = {s0, s3, s5, s3, s1, s4, s5, s4, s2};
  // sigma_r = R S R^T, its six components: RS = R S first.
  v4 RS[9];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      RS[3 * r + c] = R[3 * r] * S[c] + R[3 * r + 1] * S[3 + c] + R[3 * r + 2] * S[6 + c];
  auto rot = [&](int r, int c) {
    return RS[3 * r] * R[3 * c] + RS[3 * r + 1] * R[3 * c + 1] + RS[3 * r + 2] * R[3 * c + 2];
  };
  const v4 de[6] = {G[0], G[4], G[8], 0.5 * (G[1] + G[3]), 0.5 * (G[5] + G[7]),
                    0.5 * (G[2] + G[6])};
  const v4 lam_tr = lambda * (de[0] + de[1] + de[2]);
  detail::st(h.t[0], rot(0, 0) + lam_tr + 2.0 * mu * de[0]);
  detail::st(h.t[1], rot(1, 1) + lam_tr + 2.0 * mu * de[1]);
  detail::st(h.t[2], rot(2, 2) + lam_tr + 2.0 * mu * de[2]);
  detail::st(h.t[3], rot(0, 1) + 2.0 * mu * de[3]);
  detail::st(h.t[4], rot(1, 2) + 2.0 * mu * de[4]);
  detail::st(h.t[5], rot(0, 2) + 2.0 * mu * de[5]);
}

template <class Hardening>
void hypoelastic_return(const char* model, const Elasticity& el, const Hardening& hard, int ss,
                        const PointSpan& pts) {
  detail::check_span_sizes(model, pts);
  const std::size_t n = pts.F.size();
  if (pts.state.size() != n * static_cast<std::size_t>(ss))
    throw std::invalid_argument(std::string(model) + "::update: state has " +
                                std::to_string(pts.state.size()) + " doubles, expected " +
                                std::to_string(n * static_cast<std::size_t>(ss)));
  const double lambda = el.lambda, mu = el.mu, modulus = el.lambda + 2.0 * el.mu;
  HypoTrial h;
  for (std::size_t i0 = 0; i0 < n; i0 += 4) {
    const int m = static_cast<int>(std::min<std::size_t>(4, n - i0));
    // The lanes past the span's end repeat its last point (computed, not kept).
    for (int l = 0; l < 4; ++l) {
      const std::size_t i = i0 + std::min(l, m - 1);
      const double* s = pts.state.data() + i * ss;
      const Mat3& F1 = pts.F[i];
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
          h.h0[3 * r + c][l] = s[3 * r + c];
          h.h1[3 * r + c][l] = F1(r, c) - (r == c ? 1.0 : 0.0);
        }
      for (int k = 0; k < 6; ++k) h.s[k][l] = pts.stress[i][k];
    }
    hypoelastic_trial(h, lambda, mu);
    for (int l = 0; l < m; ++l) {
      const std::size_t i = i0 + l;
      double* s = pts.state.data() + i * ss;
      const double j1 = det3(pts.F[i]);
      if (!(j1 > 0)) {
        detail::set_nan(pts.stress[i], pts.wave_speed[i]);
        continue;
      }
      const double t[6] = {h.t[0][l], h.t[1][l], h.t[2][l], h.t[3][l], h.t[4][l], h.t[5][l]};
      const double p = (t[0] + t[1] + t[2]) / 3.0;
      double dev[6] = {t[0] - p, t[1] - p, t[2] - p, t[3], t[4], t[5]};
      const double q_tr =
          std::sqrt(1.5 * (dev[0] * dev[0] + dev[1] * dev[1] + dev[2] * dev[2] +
                           2.0 * (dev[3] * dev[3] + dev[4] * dev[4] + dev[5] * dev[5])));
      // The scalar history after the 9 slots of F - I, at the finite-strain
      // layout's offsets (kHypoelasticShift).
      double* hist = s + kHypoelasticShift;
      const Flow fl = hard.solve(q_tr, 3.0 * mu, hist, pts.dt);
      if (fl.deps > 0) {
        const double scale = 1.0 - 3.0 * mu * fl.deps / q_tr;
        for (double& d : dev) d *= scale;
        hard.commit(hist, fl);
      }
      Vec6& out = pts.stress[i];
      out << dev[0] + p, dev[1] + p, dev[2] + p, dev[3], dev[4], dev[5];
      for (int k = 0; k < 9; ++k) s[k] = h.h1[k][l];
      const double norm = std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2] +
                                    2.0 * (out[3] * out[3] + out[4] * out[4] + out[5] * out[5]));
      pts.wave_speed[i] = std::sqrt((modulus + 2.0 * norm) * j1 / el.rho);
    }
  }
}

// The equation of state of a model, its rho0 the model's density (0 in the
// parameters reads as the density; any other value must be it).
std::optional<MieGruneisen> make_eos(const char* model, double density,
                                     const std::optional<MieGruneisenParams>& p) {
  if (!p) return std::nullopt;
  MieGruneisenParams q = *p;
  if (q.rho0 == 0) q.rho0 = density;
  if (q.rho0 != density)
    detail::reject(model, "eos.rho0", q.rho0,
                   "the density " + std::to_string(density) + " (kg/m^3) or 0");
  return MieGruneisen(q);
}

// The formulation and its state shift; hypoelastic with an eos is not built.
void set_formulation(const char* model, PlasticFormulation f, bool eos, PlasticFormulation& out,
                     int& shift) {
  if (f == PlasticFormulation::hypoelastic && eos)
    throw std::invalid_argument(std::string(model) +
                                ": formulation hypoelastic with an eos is not implemented (use "
                                "the finite_strain formulation, the default, with an eos)");
  out = f;
  shift = f == PlasticFormulation::hypoelastic ? kHypoelasticShift : 0;
}

// The bound at F = I with the EOS bulk term: rho c^2 = rho0 c0^2 + 4/3 mu
// (hencky_shear_wave_speed_bound with J = 1, E = 0, dP/deta = rho0 c0^2).
double eos_reference_speed(const MieGruneisen& eos, double mu) {
  const MieGruneisenParams& q = eos.params();
  return std::sqrt((q.rho0 * q.c0 * q.c0 + 4.0 / 3.0 * mu) / q.rho0);
}

}  // namespace

// ---------------------------------------------------------------- J2Plasticity

J2Plasticity::J2Plasticity(const J2PlasticityParams& p) {
  constexpr const char* model = "J2Plasticity";
  detail::check_elastic_constants(model, p.density, p.young, p.poisson);
  detail::check_positive(model, "yield", p.yield, " (Pa)");
  detail::check_non_negative(model, "hardening", p.hardening, " (Pa)");
  const detail::Lame l = detail::lame(p.young, p.poisson);
  rho_ = p.density;
  lambda_ = l.lambda;
  mu_ = l.mu;
  yield_ = p.yield;
  hardening_ = p.hardening;
  eos_ = make_eos(model, p.density, p.eos);
  set_formulation(model, p.formulation, eos_.has_value(), formulation_, shift_);
}

double J2Plasticity::reference_wave_speed() const {
  return eos_ ? eos_reference_speed(*eos_, mu_) : std::sqrt((lambda_ + 2.0 * mu_) / rho_);
}

void J2Plasticity::update(const PointSpan& pts) const {
  const LinearHardening hard{yield_, hardening_};
  if (formulation_ == PlasticFormulation::hypoelastic)
    hypoelastic_return("J2Plasticity", {rho_, lambda_, mu_}, hard, state_size(), pts);
  else if (eos_)
    radial_return<true>("J2Plasticity", {rho_, lambda_, mu_}, hard, kStateSize + 1, &*eos_,
                        kInternalEnergy, pts);
  else
    radial_return<false>("J2Plasticity", {rho_, lambda_, mu_}, hard, kStateSize, nullptr, 0, pts);
}

double J2Plasticity::strain_energy_density(const Mat3&) const {
  return std::numeric_limits<double>::quiet_NaN();
}

// ---------------------------------------------------------------- JohnsonCook

JohnsonCook::JohnsonCook(const JohnsonCookParams& p) : p_(p) {
  constexpr const char* model = "JohnsonCook";
  detail::check_elastic_constants(model, p.density, p.young, p.poisson);
  detail::check_positive(model, "A", p.A, " (Pa)");
  detail::check_non_negative(model, "B", p.B, " (Pa)");
  detail::check_positive(model, "n", p.n, "");
  detail::check_non_negative(model, "C", p.C, "");
  detail::check_positive(model, "m", p.m, "");
  detail::check_positive(model, "reference_strain_rate", p.reference_strain_rate, " (1/s)");
  detail::check_non_negative(model, "room_temperature", p.room_temperature, " (K)");
  if (!(p.melt_temperature > p.room_temperature) || !std::isfinite(p.melt_temperature))
    detail::reject(model, "melt_temperature", p.melt_temperature,
                   "finite and above room_temperature (K)");
  detail::check_positive(model, "specific_heat", p.specific_heat, " (J/(kg K))");
  if (!(p.taylor_quinney >= 0 && p.taylor_quinney <= 1))
    detail::reject(model, "taylor_quinney", p.taylor_quinney, "in [0, 1]");
  const detail::Lame l = detail::lame(p.young, p.poisson);
  rho_ = p.density;
  lambda_ = l.lambda;
  mu_ = l.mu;
  eos_ = make_eos(model, p.density, p.eos);
  set_formulation(model, p.formulation, eos_.has_value(), formulation_, shift_);
}

double JohnsonCook::reference_wave_speed() const {
  return eos_ ? eos_reference_speed(*eos_, mu_) : std::sqrt((lambda_ + 2.0 * mu_) / rho_);
}

double JohnsonCook::flow_stress(double eps_p, double rate, double temperature) const {
  const double t_star = std::clamp(
      (temperature - p_.room_temperature) / (p_.melt_temperature - p_.room_temperature), 0.0, 1.0);
  const double r = rate / p_.reference_strain_rate;
  return (p_.A + p_.B * std::pow(eps_p, p_.n)) * (r > 1.0 ? 1.0 + p_.C * std::log(r) : 1.0) *
         (1.0 - std::pow(t_star, p_.m));
}

void JohnsonCook::update(const PointSpan& pts) const {
  const JohnsonCookFlow flow{p_, rho_ * p_.specific_heat};
  if (formulation_ == PlasticFormulation::hypoelastic)
    hypoelastic_return("JohnsonCook", {rho_, lambda_, mu_}, flow, state_size(), pts);
  else if (eos_)
    radial_return<true>("JohnsonCook", {rho_, lambda_, mu_}, flow, kStateSize + 1, &*eos_,
                        kInternalEnergy, pts);
  else
    radial_return<false>("JohnsonCook", {rho_, lambda_, mu_}, flow, kStateSize, nullptr, 0, pts);
}

double JohnsonCook::strain_energy_density(const Mat3&) const {
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace impact::materials
