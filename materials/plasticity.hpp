// Finite-strain J2 plasticity: linear isotropic hardening (J2Plasticity) and
// Johnson-Cook (JohnsonCook). Same interface as the elastic models of
// material.hpp (density, state_size, update over a PointSpan, wave speed in
// the same pass); both are in the Material variant (material_model.hpp).
//
// Model (Simo, CMAME 99 (1992) 61-112; Simo & Hughes, Computational
// Inelasticity, 1998, Ch. 9): multiplicative split F = F_e F_p,
// Hencky elasticity on the elastic left stretch, von Mises yield on the
// Kirchhoff stress, associative flow, exponential-map integration. Per step:
//   b_e^tr = F C_p^-1(n) F^T                  (elastic trial, F at t^{n+1})
//   eps^tr = 1/2 ln b_e^tr (principal values), tau^tr = lambda tr(eps) I + 2 mu eps
//   radial return in the principal logarithmic strains (the small-strain
//   algorithm, exact for linear hardening), tau = Kirchhoff, sigma = tau / J
//   C_p^-1(n+1) = F^-1 b_e F^-T.
// Details, formulas and the rejected alternatives are in plasticity.cpp.
//
// The state (state_size() doubles per point) starts all zero, which is the
// virgin state: no plastic strain, room temperature. Its layout is given by
// the k* offsets below; the accessors read it for output. It is a function
// of the deformation history, so strain_energy_density(F) is not defined
// (NaN); the plastic work per unit reference volume is kept in the state
// instead. update() commits the state: call it once per step (a step that is
// retried with a smaller dt must restore the state it started from). The
// stress passed in is not read.
//
// Stress measures: the yield condition is on the Kirchhoff stress tau = J
// sigma (Simo 1992). For metals J differs from 1 by the elastic volume change
// only (a few 1e-3 below 10 GPa of pressure), which is the difference from a
// yield condition on the Cauchy stress.
//
// Shocks: with an `eos` (Mie-Gruneisen, eos.hpp) the pressure comes from the
// equation of state, p(eta, E), and only the deviatoric part of the stress
// from the plasticity model (the Hencky volumetric part K ln J / J is
// dropped): sigma = dev(sigma_plastic) - p I. The point then keeps its
// internal energy E (J/m^3 of reference volume, total: elastic, plastic and
// the work of the bulk viscosity) in one more state slot, kInternalEnergy,
// and update() needs the work of the step from the engine in pts.work
// (PointWork, material.hpp); the wave speed is the Hencky shear bound with
// the bulk term rho c_b^2 of the equation of state (wave_speed.hpp).
// Sources and the energy scheme: plasticity.cpp. Johnson-Cook's temperature
// still follows its plastic work only (taylor_quinney W_p / (rho0 c_p)), not
// E: the shock's viscous heating does not soften its flow stress.
#pragma once

#include <optional>
#include <span>

#include "eos.hpp"
#include "material.hpp"

namespace impact::materials {

// How the elastic part is integrated (a contract addition, README.md):
// - finite_strain (the default): the exponential-map return above, Hencky
//   elasticity on b_e, objective at any rotation, exactly hyperelastic in
//   an elastic history; one eigen-decomposition per point and step.
// - hypoelastic: the Cauchy stress integrated in its Jaumann rate with the
//   incrementally objective rotation of Hughes & Winget (IJNME 15 (1980)
//   1862-1867), sigma^{n+1} = R sigma^n R^T + C : d eps, and the
//   small-strain radial return on it (the update OpenRadioss and LS-DYNA run
//   by default). About 4x cheaper per point (no eigen-decomposition, no
//   logarithms). What it gives up: the elastic part is not hyperelastic (a
//   closed elastic strain cycle can leave stress and dissipate or create
//   energy at second order in the strain), the Jaumann rate oscillates under
//   large elastic shear (Dienes 1979), and the yield condition is on the
//   Cauchy stress; for metals, whose elastic strains stay below 1%, none of
//   this shows (the Taylor bar agrees with the finite-strain form within
//   the reference band, tests/verification). Details in plasticity.cpp.
enum class PlasticFormulation { finite_strain, hypoelastic };

// sigma_y = yield + hardening * eps_p (linear isotropic hardening, Pa).
struct J2PlasticityParams {
  double density = 0, young = 0, poisson = 0;
  double yield = 0;      // initial yield stress (Pa), > 0
  double hardening = 0;  // H = d sigma_y / d eps_p (Pa), >= 0 (0: perfectly plastic)
  // The pressure from an equation of state instead of Hencky's; its rho0
  // must be `density` (0 reads as `density`).
  std::optional<MieGruneisenParams> eos = {};
  PlasticFormulation formulation = PlasticFormulation::finite_strain;
};

// The state of the hypoelastic formulation: F^n - I (9 doubles, row-major)
// where the finite-strain one keeps C_p^-1 - I (6), every later slot moved
// by kHypoelasticShift; the accessors below account for it. With an eos the
// hypoelastic formulation is refused (std::invalid_argument): not built yet.
inline constexpr int kHypoelasticShift = 3;

class J2Plasticity {
 public:
  // State layout per point (offsets into the point's state_size() doubles).
  static constexpr int kInversePlasticStretch = 0;    // 6: C_p^-1 - I, Voigt xx yy zz xy yz xz
  static constexpr int kEquivalentPlasticStrain = 6;  // eps_p = int sqrt(2/3 d_p : d_p) dt
  static constexpr int kPlasticWork = 7;  // J/m^3 of reference volume, sum of sigma_y d eps_p
  static constexpr int kStateSize = 8;    // without an eos
  // With an eos only (state_size() is then kStateSize + 1): the internal
  // energy E, J/m^3 of reference volume.
  static constexpr int kInternalEnergy = 8;

  explicit J2Plasticity(const J2PlasticityParams& p);
  double density() const { return rho_; }
  int state_size() const { return (eos_ ? kStateSize + 1 : kStateSize) + shift_; }
  PlasticFormulation formulation() const { return formulation_; }
  // The equation of state, if any.
  const std::optional<MieGruneisen>& eos() const { return eos_; }
  double lame_lambda() const { return lambda_; }
  double shear_modulus() const { return mu_; }
  double bulk_modulus() const { return lambda_ + 2.0 / 3.0 * mu_; }
  double yield_stress() const { return yield_; }
  double hardening_modulus() const { return hardening_; }
  // sqrt((lambda + 2 mu) / rho0), the elastic dilatational speed at F = I;
  // with an eos sqrt((rho0 c0^2 + 4/3 mu) / rho0).
  double reference_wave_speed() const;
  // pts.state: state_size() doubles per point, all zero at the start.
  // A point with det F <= 0 gets NaN stress and wave speed; its state is
  // left as it was. With an eos, pts.work has one entry per point (throws
  // std::invalid_argument otherwise), and a point past the limiting
  // compression of the Hugoniot (eos.hpp) gets NaN stress and wave speed.
  void update(const PointSpan& pts) const;
  // Not a function of F alone: always NaN (see plastic_work).
  double strain_energy_density(const Mat3& F) const;

  // Accessors for output; `state` is the whole span, `point` its index.
  double equivalent_plastic_strain(std::span<const double> state, int point) const {
    return state[static_cast<std::size_t>(point) * state_size() + kEquivalentPlasticStrain +
                 shift_];
  }
  double plastic_work(std::span<const double> state, int point) const {
    return state[static_cast<std::size_t>(point) * state_size() + kPlasticWork + shift_];
  }
  // E (J/m^3 of reference volume) with an eos, 0 without.
  double internal_energy(std::span<const double> state, int point) const {
    return eos_ ? state[static_cast<std::size_t>(point) * state_size() + kInternalEnergy + shift_]
                : 0.0;
  }

 private:
  double rho_ = 0, lambda_ = 0, mu_ = 0, yield_ = 0, hardening_ = 0;
  std::optional<MieGruneisen> eos_;
  PlasticFormulation formulation_ = PlasticFormulation::finite_strain;
  int shift_ = 0;  // kHypoelasticShift when hypoelastic
};

// Johnson & Cook, Proc. 7th Int. Symp. on Ballistics, The Hague, 1983, 541-547:
//   sigma_y = (A + B eps_p^n) (1 + C ln(max(rate / reference_strain_rate, 1))) (1 - T*^m),
//   T* = (T - room_temperature) / (melt_temperature - room_temperature) clamped to [0, 1],
//   rate = d eps_p / dt, adiabatic heating rho0 c_p dT = taylor_quinney sigma_y d eps_p.
struct JohnsonCookParams {
  double density = 0, young = 0, poisson = 0;
  double A = 0;                      // Pa, > 0
  double B = 0;                      // Pa, >= 0
  double n = 0;                      // > 0
  double C = 0;                      // >= 0
  double m = 0;                      // > 0
  double reference_strain_rate = 0;  // 1/s, > 0
  double melt_temperature = 0;       // K, > room_temperature
  double room_temperature = 0;       // K, >= 0 (the initial temperature)
  double specific_heat = 0;          // J/(kg K), > 0
  double taylor_quinney = 0;         // fraction of plastic work turned into heat, in [0, 1]
  std::optional<MieGruneisenParams> eos = {};  // as J2PlasticityParams::eos
  PlasticFormulation formulation = PlasticFormulation::finite_strain;
};

class JohnsonCook {
 public:
  static constexpr int kInversePlasticStretch = 0;    // 6: C_p^-1 - I, Voigt
  static constexpr int kEquivalentPlasticStrain = 6;  // eps_p
  static constexpr int kPlasticWork = 7;              // J/m^3 of reference volume
  static constexpr int kTemperatureRise = 8;          // T - room_temperature (K)
  static constexpr int kStateSize = 9;                // without an eos
  static constexpr int kInternalEnergy = 9;           // with an eos only, as J2Plasticity

  explicit JohnsonCook(const JohnsonCookParams& p);
  double density() const { return rho_; }
  int state_size() const { return (eos_ ? kStateSize + 1 : kStateSize) + shift_; }
  PlasticFormulation formulation() const { return formulation_; }
  const std::optional<MieGruneisen>& eos() const { return eos_; }
  double lame_lambda() const { return lambda_; }
  double shear_modulus() const { return mu_; }
  double bulk_modulus() const { return lambda_ + 2.0 / 3.0 * mu_; }
  const JohnsonCookParams& params() const { return p_; }
  double reference_wave_speed() const;
  // pts.dt is the increment over which the plastic strain rate is measured;
  // dt <= 0 (the engine's first evaluation) means rate factor 1. pts.work
  // and the eos as J2Plasticity::update.
  void update(const PointSpan& pts) const;
  double strain_energy_density(const Mat3& F) const;  // NaN, as J2Plasticity
  // The flow stress at the given plastic strain, plastic strain rate (1/s)
  // and temperature (K); exposed for checks and output.
  double flow_stress(double eps_p, double rate, double temperature) const;

  double equivalent_plastic_strain(std::span<const double> state, int point) const {
    return state[static_cast<std::size_t>(point) * state_size() + kEquivalentPlasticStrain +
                 shift_];
  }
  double plastic_work(std::span<const double> state, int point) const {
    return state[static_cast<std::size_t>(point) * state_size() + kPlasticWork + shift_];
  }
  double temperature(std::span<const double> state, int point) const {
    return p_.room_temperature +
           state[static_cast<std::size_t>(point) * state_size() + kTemperatureRise + shift_];
  }
  double internal_energy(std::span<const double> state, int point) const {
    return eos_ ? state[static_cast<std::size_t>(point) * state_size() + kInternalEnergy + shift_]
                : 0.0;
  }

 private:
  JohnsonCookParams p_;
  double rho_ = 0, lambda_ = 0, mu_ = 0;
  std::optional<MieGruneisen> eos_;
  PlasticFormulation formulation_ = PlasticFormulation::finite_strain;
  int shift_ = 0;  // as J2Plasticity
};

}  // namespace impact::materials
