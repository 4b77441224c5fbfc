// The materials and element families a scene names, as the engine runs them.
#include <limits>
#include <optional>
#include <stdexcept>

#include "setup/setup_parts.hpp"

namespace impact {

materials::Material make_material(const MaterialDef& d) {
  try {
    // A rigid material has a density only; its slot in Model::materials keeps
    // the indices aligned and is never evaluated (rigid batches compute no
    // stress: compute_internal_forces skips them).
    if (d.model == "rigid") return materials::Elastic({d.density, 1.0, 0.0});
    // elastic with formulation hypoelastic (a contract addition, README.md):
    // the Jaumann-rate update of the plasticity models (Hughes & Winget
    // 1980, materials/plasticity.hpp) with a yield stress no trial stress
    // reaches, so it never returns: linear elasticity in the objective rate
    // form, without Hencky's eigen-decomposition and logarithms (what
    // OpenRadioss and LS-DYNA run for an elastic solid by default).
    if (d.model == "elastic" && d.formulation == "hypoelastic")
      return materials::J2Plasticity({d.density, d.young, d.poisson,
                                      std::numeric_limits<double>::max(), 0.0, std::nullopt,
                                      materials::PlasticFormulation::hypoelastic});
    if (d.model == "elastic") return materials::Elastic({d.density, d.young, d.poisson});
    if (d.model == "linear_elastic")
      return materials::LinearElastic({d.density, d.young, d.poisson});
    if (d.model == "neo_hookean") return materials::NeoHookean({d.density, d.young, d.poisson});
    if (d.model == "mooney_rivlin")
      return materials::MooneyRivlin({d.density, d.c10, d.c01, d.bulk});
    if (d.model == "ogden") return materials::Ogden({d.density, d.mu, d.alpha, d.bulk});
    std::optional<materials::MieGruneisenParams> eos;
    if (d.eos) eos = materials::MieGruneisenParams{d.density, d.eos->c0, d.eos->s, d.eos->gamma0};
    const auto formulation = d.formulation == "hypoelastic"
                                 ? materials::PlasticFormulation::hypoelastic
                                 : materials::PlasticFormulation::finite_strain;
    if (d.model == "j2_plasticity")
      return materials::J2Plasticity(
          {d.density, d.young, d.poisson, d.yield, d.hardening, eos, formulation});
    if (d.model == "johnson_cook")
      return materials::JohnsonCook({d.density, d.young, d.poisson, d.A, d.B, d.n, d.C, d.m,
                                     d.reference_strain_rate, d.melt_temperature,
                                     d.room_temperature, d.specific_heat, d.taylor_quinney, eos,
                                     formulation});
    // The loader takes `eos` on the two models above only.
    if (d.eos) throw SceneError(d.eos->where, "model '" + d.model + "' cannot take an eos");
  } catch (const std::invalid_argument& e) {
    throw SceneError(d.where, e.what());
  }
  throw SceneError(d.where, "material model '" + d.model + "' is not implemented");
}

materials::Failure make_failure(const FailureDef& d) {
  materials::FailureParams p;
  p.model = d.model == "plastic_strain" ? materials::FailureParams::Model::plastic_strain
                                        : materials::FailureParams::Model::johnson_cook;
  p.value = d.value;
  p.d1 = d.d1;
  p.d2 = d.d2;
  p.d3 = d.d3;
  p.d4 = d.d4;
  p.d5 = d.d5;
  try {
    return materials::Failure(p);
  } catch (const std::invalid_argument& e) {
    throw SceneError(d.where, e.what());
  }
}

// The mesh topology of a scene's element name (hex8_full runs a hex8 mesh).
ElementType element_type(const BodyDef& b) {
  if (b.element == "hex8" || b.element == "hex8_full") return ElementType::hex8;
  if (b.element == "quad4") return ElementType::quad4;
  if (b.element == "tet4") return ElementType::tet4;
  if (b.element == "tri3") return ElementType::tri3;
  throw SceneError(b.where, "element '" + b.element + "' is not implemented");
}

}  // namespace impact
