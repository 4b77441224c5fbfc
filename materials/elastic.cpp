// Hencky (logarithmic-strain) isotropic elasticity.
//
// Model (Hencky 1933; the "simple stretch-based hyperelastic material" of
// Bonet & Wood, Nonlinear Continuum Mechanics for Finite Element Analysis,
// 2nd ed., 2008, Sec. 6.6; its range of validity, moderate strains, in
// Anand, J. Appl. Mech. 46 (1979) 78-82):
//   b = F F^T = sum_a x_a n_a n_a^T      (x_a = lambda_a^2, squared stretches)
//   h = 1/2 ln b = sum_a h_a n_a n_a^T   (h_a = ln lambda_a, tr h = ln J)
//   W = mu h:h + lambda/2 (tr h)^2       (per unit reference volume)
//   tau = dW/dh = lambda tr(h) I + 2 mu h   (Kirchhoff; coaxial with b)
//   sigma = tau / J
// For an isotropic W(lambda_1, lambda_2, lambda_3), tau_a = dW/d(ln lambda_a)
// (Bonet & Wood Sec. 6.6; Ogden, Non-Linear Elastic Deformations, 1984,
// Ch. 4), which is the line above. Objective: b, hence sigma, transform
// as R (.) R^T under F -> R F. Small strains: h = eps + O(eps^2), J = 1 +
// O(eps), so sigma = lambda tr(eps) I + 2 mu eps + O(eps^2).
//
// Numerics: b - I and J - 1 come from H = F - I (kinematics.hpp), the
// eigen-decomposition of b - I is Jacobi (sym_eigen.hpp), h_a =
// 1/2 log1p(eig(b - I)). Relative accuracy of sigma about 1e-15 at any
// strain, 1e-6 included.
//
// Wave speed: the acoustic-tensor bound with the Hencky terms
// (wave_speed.hpp, hencky_wave_speed_bound, shared with the plasticity
// models).
#include <algorithm>
#include <cmath>

#include "kinematics.hpp"
#include "material.hpp"
#include "parameters.hpp"
#include "sym_eigen.hpp"
#include "wave_speed.hpp"

namespace impact::materials {

IsotropicElasticity::IsotropicElasticity(const char* model, double density, double young, double poisson) {
  detail::check_elastic_constants(model, density, young, poisson);
  const detail::Lame l = detail::lame(young, poisson);
  rho_ = density;
  lambda_ = l.lambda;
  mu_ = l.mu;
}

double IsotropicElasticity::reference_wave_speed() const { return std::sqrt((lambda_ + 2.0 * mu_) / rho_); }

Elastic::Elastic(const ElasticParams& p) : IsotropicElasticity("Elastic", p.density, p.young, p.poisson) {}

void Elastic::update(const PointSpan& pts) const {
  detail::for_each_stretch(
      "Elastic", pts,
      [&](const detail::SymEigenLanes& e, int l, double jm1, const double (&d)[3], Vec6& out,
          double& c) {
        const double j = 1.0 + jm1;
        const double h[3] = {0.5 * std::log1p(d[0]), 0.5 * std::log1p(d[1]),
                             0.5 * std::log1p(d[2])};
        const double lam_tr = lambda_ * (h[0] + h[1] + h[2]);
        const double sig[3] = {(lam_tr + 2.0 * mu_ * h[0]) / j, (lam_tr + 2.0 * mu_ * h[1]) / j,
                               (lam_tr + 2.0 * mu_ * h[2]) / j};
        out = detail::from_principal(e, l, sig);  // sigma = sum_k sig_k v_k v_k^T
        c = detail::hencky_wave_speed_bound(bulk_modulus(), mu_, rho_, j, d, h);
      });
}

double Elastic::strain_energy_density(const Mat3& F) const {
  const detail::LeftStretch s = detail::left_stretch(F);
  if (!(s.jm1 > -1.0)) return std::numeric_limits<double>::quiet_NaN();
  detail::SymEigenLanes e;
  detail::sym_eigen_one(e, s.a);
  double hh = 0.0, tr = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double h = 0.5 * std::log1p(e.d[k][0]);
    hh += h * h;
    tr += h;
  }
  return mu_ * hh + 0.5 * lambda_ * tr * tr;
}

}  // namespace impact::materials
