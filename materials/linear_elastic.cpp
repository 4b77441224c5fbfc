// Small-strain (linear) isotropic elasticity, the law of the classical
// closed forms (Hertz contact, the elastic wave solutions).
//
// Model (Hooke's law in Lame form; e.g. Timoshenko & Goodier, Theory of
// Elasticity, 3rd ed., 1970, Ch. 1; Belytschko, Liu & Moran, Nonlinear
// Finite Elements for Continua and Structures, 2000, Ch. 5):
//   eps   = sym(F) - I = 1/2 (H + H^T),  H = F - I   (infinitesimal strain)
//   sigma = lambda tr(eps) I + 2 mu eps               (taken as the Cauchy stress)
//   W     = mu eps:eps + lambda/2 (tr eps)^2          (per unit reference volume)
//
// What it is not:
// - Objective. Under F -> R F, eps does not rotate: a rigid rotation R
//   alone gives eps = sym(R) - I, second order in the angle (about z by t:
//   eps_xx = eps_yy = cos t - 1, sigma_xx = 2 (lambda + mu)(cos t - 1)).
//   It is for problems whose rotations are as small as their strains; a
//   spinning or tumbling body needs `elastic` (Hencky). Belytschko, Liu &
//   Moran (2000, Ch. 3 and 5) on why finite-rotation codes use objective
//   measures instead.
// - Hyperelastic at finite strain. The engine's internal energy is the
//   trapezoidal work of the nodal forces (account_energy.cpp), per unit
//   reference volume int J sigma : d dt = int P : dF with P = J sigma F^-T,
//   while dW/dF = C : sym(H) = sigma exactly. P = sigma + O(|H| sigma), so
//   along a loading path the engine's work is W to first order in the
//   strain. On the straight path F = I + t H (t from 0 to 1), with
//   J = 1 + t tr H + .. and F^-1 = I - t H + .., it is
//     W (1 + 2/3 (tr H - sigma:H^2 / sigma:H) + O(|H|^2)),
//   sigma = C : eps the final stress (pure dilatation H = e I: 1 + 4 e / 3),
//   and exactly W in uniaxial strain along an axis (P_xx = J sigma_xx / F_xx
//   = sigma_xx); a closed strain cycle can leave O(|H|^3) of work per unit
//   volume. The energy balance (SCENE.md) compares the engine's own work
//   with the kinetic energy, so it stays closed whatever the law; W is not
//   used by the engine, only by checks. Where a cycle's work would show is
//   the restitution of an impact: test_hertz measures it.
//
// Wave speed (bound for the stable step). With the acoustic tensor of
// wave_speed.hpp, A_ijkl = c_ijkl + delta_ik sigma_jl for this sigma(F):
// for a wave of normal n and polarisation m (unit, current configuration)
// the variation dF = (m (x) n) F gives d(P) F^T / J = tr(g) sigma + C :
// sym(g F) - sigma g^T (g = m (x) n), and the first and last terms cancel
// in the quadratic form, leaving
//   rho c^2 = (lambda + mu)(n.F m)(n.m) + mu (n.F n)
//          <= (lambda + mu)(n.F n + |F^T n|) / 2 + mu (n.F n)   (max over m)
//          <= (lambda + 2 mu) s_max(F),
// s_max the largest singular value of F (lambda + mu = mu / (1 - 2 nu) > 0
// and mu > 0 for -1 < nu < 0.5). s_max^2 = 1 + lambda_max(b - I) and
// lambda_max(b - I) <= g, the largest Gershgorin row bound max_i (A_ii +
// sum_j!=i |A_ij|) of A = b - I (kinematics.hpp, no eigen-solve), so
//   c = sqrt((lambda + 2 mu) J sqrt(1 + g) / rho0)   (rho = rho0 / J).
// Exact at F = I (the reference speed, bitwise) and in uniaxial strain
// along an axis (the fastest wave is then longitudinal along the axis in
// tension, across it in compression); the test measures it against the
// sampled acoustic tensor on the large deformations of the other models.
#include <algorithm>
#include <cmath>
#include <limits>

#include "kinematics.hpp"
#include "material.hpp"
#include "parameters.hpp"

namespace impact::materials {
namespace {

// eps = 1/2 (H + H^T) in Voigt order xx, yy, zz, xy, yz, xz; F(i, i) - 1 is
// exact (Sterbenz, kinematics.hpp), so the strain adds no rounding to F's.
struct SmallStrain {
  double e[6];
  double trace() const { return e[0] + e[1] + e[2]; }
};
SmallStrain small_strain(const Mat3& F) {
  return {{F(0, 0) - 1.0, F(1, 1) - 1.0, F(2, 2) - 1.0, 0.5 * (F(0, 1) + F(1, 0)),
           0.5 * (F(1, 2) + F(2, 1)), 0.5 * (F(0, 2) + F(2, 0))}};
}

}  // namespace

LinearElastic::LinearElastic(const LinearElasticParams& p)
    : IsotropicElasticity("LinearElastic", p.density, p.young, p.poisson) {}

// Point by point (no eigen-solve). detail::for_each_point is not used: it
// hands its kernel the left stretch only, and the law needs F itself.
void LinearElastic::update(const PointSpan& pts) const {
  detail::check_span_sizes("LinearElastic", pts);
  const double l2m = lambda_ + 2.0 * mu_;
  const std::size_t n = pts.F.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Mat3& F = pts.F[i];
    const detail::LeftStretch s = detail::left_stretch(F);
    Vec6& out = pts.stress[i];
    double& c = pts.wave_speed[i];
    if (!(s.jm1 > -1.0)) {  // J <= 0 or NaN: the rule of every model (material.hpp)
      detail::set_nan(out, c);
      continue;
    }
    const SmallStrain eps = small_strain(F);
    const double lam_tr = lambda_ * eps.trace();
    out << lam_tr + 2.0 * mu_ * eps.e[0], lam_tr + 2.0 * mu_ * eps.e[1],
        lam_tr + 2.0 * mu_ * eps.e[2], 2.0 * mu_ * eps.e[3], 2.0 * mu_ * eps.e[4],
        2.0 * mu_ * eps.e[5];
    const double* a = s.a;  // b - I, Voigt
    const double g =
        std::max({a[0] + std::abs(a[3]) + std::abs(a[5]), a[1] + std::abs(a[3]) + std::abs(a[4]),
                  a[2] + std::abs(a[4]) + std::abs(a[5])});
    c = std::sqrt(l2m * (1.0 + s.jm1) * std::sqrt(std::max(1.0 + g, 0.0)) / rho_);
  }
}

double LinearElastic::strain_energy_density(const Mat3& F) const {
  if (!(detail::left_stretch(F).jm1 > -1.0)) return std::numeric_limits<double>::quiet_NaN();
  const SmallStrain eps = small_strain(F);
  const double* e = eps.e;
  const double ee =
      e[0] * e[0] + e[1] * e[1] + e[2] * e[2] + 2.0 * (e[3] * e[3] + e[4] * e[4] + e[5] * e[5]);
  const double tr = eps.trace();
  return mu_ * ee + 0.5 * lambda_ * tr * tr;
}

}  // namespace impact::materials
