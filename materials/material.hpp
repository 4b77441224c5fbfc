// Constitutive laws: deformation gradient (and state, dt) in, Cauchy stress
// and the dilatational wave speed out, over a span of integration points.
// Leaf library: depends on Eigen only. The engine dispatches once per element
// batch (std::visit over Material), never per point.
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>
#include <variant>

namespace impact::materials {

using Mat3 = Eigen::Matrix3d;
// Symmetric tensor in Voigt order xx, yy, zz, xy, yz, xz (no factor 2).
using Vec6 = Eigen::Matrix<double, 6, 1>;

Vec6 to_voigt(const Mat3& s);
Mat3 from_voigt(const Vec6& v);

// The mechanical work of one step on an integration point, per unit
// reference volume (J/m^3), as the engine measures it: for the models that
// keep an internal energy (an equation of state, plasticity.hpp) the
// increment of the step is
//   dE = known + sum_k sigma_k strain_k   (k over the 6 Voigt components),
// sigma the new Cauchy stress the model returns. The engine's internal
// energy is the trapezoidal work of the nodal forces, 1/2 dx . (f^n + f^{n+1})
// (account_energy.cpp), and an element's share of it is exactly this with
//   known  = 1/2 (dx . f_e^n - q tr G) / V0,   strain = 1/2 G / V0,
// dx the nodal displacements of the step, f_e^n the element's nodal forces of
// the last step (bulk viscosity included), G the work-conjugate geometry of
// the new configuration (dx . f_e^{n+1} = (sigma - q I) : G; its shear
// components doubled, so that the Voigt sum above is the full contraction)
// and q the bulk viscosity of the step (compute_internal_forces.cpp). The
// default (all zero) is no work.
struct PointWork {
  double known = 0;
  Vec6 strain = Vec6::Zero();
};

// Everything a material reads and writes for a span of integration points.
// Sizes: F, stress and wave_speed have one entry per point (update throws
// std::invalid_argument otherwise). A point whose J = det F is not positive
// (inverted or degenerate element) gets NaN stress and NaN wave speed, so
// that the engine's non-finite check stops the run at that element.
struct PointSpan {
  std::span<const Mat3> F;       // deformation gradient at the new time
  std::span<Vec6> stress;        // in: the previous Cauchy stress; out: the new one
  std::span<double> wave_speed;  // out: dilatational wave speed in the current state (m/s);
                                 // an upper bound on the fastest plane wave, equal to the
                                 // dilatational speed at F = I (see README.md)
  std::span<double> state;       // state_size() doubles per point (history variables)
  double dt = 0;                 // the time increment (s)
  // Models with an equation of state only (has_eos, material_model.hpp): the
  // work of the step on each point (one per point); others ignore it.
  std::span<const PointWork> work = {};
};

// The constants of isotropic elasticity (Lame's, from young and poisson,
// checked with the model's name in the message) and what the two elastic
// laws below share.
class IsotropicElasticity {
 public:
  double density() const { return rho_; }
  int state_size() const { return 0; }
  double lame_lambda() const { return lambda_; }
  double shear_modulus() const { return mu_; }
  double bulk_modulus() const { return lambda_ + 2.0 / 3.0 * mu_; }
  // sqrt((lambda + 2 mu) / rho0): the dilatational wave speed at F = I (m/s).
  double reference_wave_speed() const;

 protected:
  IsotropicElasticity(const char* model, double density, double young, double poisson);
  double rho_ = 0, lambda_ = 0, mu_ = 0;
};

// Isotropic elasticity, objective under large rotation: Hencky (logarithmic)
// strain with Kirchhoff stress tau = lambda tr(h) I + 2 mu h, h = 1/2 ln(F F^T),
// sigma = tau / J. Reduces to linear elasticity for small strains.
struct ElasticParams {
  double density = 0, young = 0, poisson = 0;
};
class Elastic : public IsotropicElasticity {
 public:
  explicit Elastic(const ElasticParams& p);
  void update(const PointSpan& pts) const;
  // Stored energy per unit reference volume (J/m^3), for checks.
  // W = mu h:h + lambda/2 (tr h)^2; NaN when det F <= 0.
  double strain_energy_density(const Mat3& F) const;
};

// Small-strain (linear) isotropic elasticity: sigma = lambda tr(eps) I +
// 2 mu eps, eps = sym(F) - I, taken as the Cauchy stress. NOT objective: a
// rigid rotation R gives eps = sym(R) - I != 0, a spurious stress second
// order in the angle (2 (lambda + mu)(cos t - 1) in the plane of a rotation
// by t); for problems whose rotations are as small as their strains, where
// it is the law of the classical closed forms (Hertz). Not hyperelastic at
// finite strain either (details in linear_elastic.cpp).
struct LinearElasticParams {
  double density = 0, young = 0, poisson = 0;
};
class LinearElastic : public IsotropicElasticity {
 public:
  explicit LinearElastic(const LinearElasticParams& p);
  void update(const PointSpan& pts) const;
  // W = mu eps:eps + lambda/2 (tr eps)^2 per unit reference volume (J/m^3),
  // for checks: dW/dF = sigma exactly; the engine's work of sigma equals it
  // to first order in the strain (linear_elastic.cpp). NaN when det F <= 0.
  double strain_energy_density(const Mat3& F) const;
};

// Compressible neo-Hookean: W = mu/2 (I1bar - 3) + kappa/2 (J - 1)^2 with
// I1bar = J^(-2/3) tr(F F^T); mu and kappa from young and poisson.
struct NeoHookeanParams {
  double density = 0, young = 0, poisson = 0;
};
class NeoHookean {
 public:
  explicit NeoHookean(const NeoHookeanParams& p);
  double density() const { return rho_; }
  int state_size() const { return 0; }
  double shear_modulus() const { return mu_; }
  double bulk_modulus() const { return kappa_; }
  // sqrt((kappa + 4/3 mu) / rho0): the dilatational wave speed at F = I (m/s).
  double reference_wave_speed() const;
  void update(const PointSpan& pts) const;
  // J/m^3 per reference volume; NaN when det F <= 0.
  double strain_energy_density(const Mat3& F) const;

 private:
  double rho_ = 0, mu_ = 0, kappa_ = 0;
};

// The closed set of models and the per-batch dispatch: material_model.hpp.

}  // namespace impact::materials
