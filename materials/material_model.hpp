// The closed set of material models as one std::variant, and the
// dispatch the engine does once per element batch (std::visit), never per
// point. Output fields that only some models have (plastic strain,
// temperature) read 0 from the others.
#pragma once

#include <span>
#include <type_traits>
#include <variant>

#include "material.hpp"
#include "plasticity.hpp"
#include "rubber.hpp"

namespace impact::materials {

using Material = std::variant<Elastic, LinearElastic, NeoHookean, MooneyRivlin, Ogden, J2Plasticity,
                              JohnsonCook>;

inline double density(const Material& m) {
  return std::visit([](const auto& x) { return x.density(); }, m);
}
inline int state_size(const Material& m) {
  return std::visit([](const auto& x) { return x.state_size(); }, m);
}
inline void update(const Material& m, const PointSpan& pts) {
  std::visit([&](const auto& x) { x.update(pts); }, m);
}
inline double strain_energy_density(const Material& m, const Mat3& F) {
  return std::visit([&](const auto& x) { return x.strain_energy_density(F); }, m);
}
inline double reference_wave_speed(const Material& m) {
  return std::visit([](const auto& x) { return x.reference_wave_speed(); }, m);
}


// True when the model carries an equivalent plastic strain / a temperature.
inline bool has_plastic_strain(const Material& m) {
  return std::holds_alternative<J2Plasticity>(m) || std::holds_alternative<JohnsonCook>(m);
}
inline bool has_temperature(const Material& m) { return std::holds_alternative<JohnsonCook>(m); }

// True when the pressure comes from an equation of state: update() then
// needs PointSpan::work (material.hpp) and the model keeps an internal energy.
inline bool has_eos(const Material& m) {
  if (const auto* j2 = std::get_if<J2Plasticity>(&m)) return j2->eos().has_value();
  if (const auto* jc = std::get_if<JohnsonCook>(&m)) return jc->eos().has_value();
  return false;
}

// The internal energy per unit reference volume (J/m^3) that an equation of
// state reads; 0 for models without one.
inline double internal_energy(const Material& m, std::span<const double> state, int point) {
  if (const auto* j2 = std::get_if<J2Plasticity>(&m)) return j2->internal_energy(state, point);
  if (const auto* jc = std::get_if<JohnsonCook>(&m)) return jc->internal_energy(state, point);
  return 0.0;
}

inline double equivalent_plastic_strain(const Material& m, std::span<const double> state, int point) {
  return std::visit(
      [&](const auto& x) -> double {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, J2Plasticity> || std::is_same_v<T, JohnsonCook>)
          return x.equivalent_plastic_strain(state, point);
        else
          return 0.0;
      },
      m);
}

// Absolute temperature (K); models without one report 0.
inline double temperature(const Material& m, std::span<const double> state, int point) {
  if (const auto* jc = std::get_if<JohnsonCook>(&m)) return jc->temperature(state, point);
  return 0.0;
}

}  // namespace impact::materials
