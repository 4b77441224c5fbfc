// The materials: section (SCENE.md "Materials"): each model's keys, ranges
// and the equation of state.
#include "scene/scene_reader.hpp"

namespace impact::scene_reader {
namespace {

// linear_elastic: an addition to SCENE.md's list (README.md).
const Names kModels{"elastic", "linear_elastic", "neo_hookean",  "mooney_rivlin",
                    "ogden",   "j2_plasticity",  "johnson_cook", "rigid"};
const Names kModelsLater{};

// The keys of each model; a key of another model is named as such.
struct ModelKeys {
  std::string_view model;
  Names keys;
};
const std::vector<ModelKeys> kModelKeys{
    {"elastic", {"model", "density", "young", "poisson", "formulation", "erosion"}},
    {"linear_elastic", {"model", "density", "young", "poisson", "erosion"}},
    {"neo_hookean", {"model", "density", "young", "poisson", "erosion"}},
    {"mooney_rivlin", {"model", "density", "c10", "c01", "bulk", "erosion"}},
    {"ogden", {"model", "density", "mu", "alpha", "bulk", "erosion"}},
    {"j2_plasticity",
     {"model", "density", "young", "poisson", "yield", "hardening", "eos", "formulation",
      "failure", "erosion"}},
    {"rigid", {"model", "density"}},
    {"johnson_cook",
     {"model", "density", "young", "poisson", "A", "B", "n", "C", "m", "reference_strain_rate",
      "melt_temperature", "room_temperature", "specific_heat", "taylor_quinney", "eos",
      "formulation", "failure", "erosion"}},
};

// eos: {model: mie_gruneisen, c0, s, gamma0} (README.md, contract
// additions), all required; the ranges of materials/eos.cpp.
EosDef read_eos(const Value& v) {
  const Map m(v, {"model", "c0", "s", "gamma0"}, "for eos");
  EosDef e;
  e.where = v.where();
  e.model = m.get("model").choice("eos model", {"mie_gruneisen"});
  e.c0 = m.get("c0").in(ranges::kSoundSpeed);
  e.s = m.get("s").in(ranges::kHugoniotSlope);
  e.gamma0 = m.get("gamma0").in(ranges::kGruneisen);
  return e;
}

// failure: (README "Failure and erosion", contract addition): plastic_strain
// with its value, or johnson_cook with d1..d5 (all required: a left-out d is
// a typo more often than a 0). On j2_plasticity d4 and d5 need a strain
// rate reference and a temperature it does not have.
FailureDef read_failure(const Value& v, const std::string& model) {
  const Map raw(v, {"model", "value", "d1", "d2", "d3", "d4", "d5"}, "for failure");
  FailureDef f;
  f.where = v.where();
  f.model = raw.get("model").choice("failure model", {"plastic_strain", "johnson_cook"});
  if (f.model == "plastic_strain") {
    const Map m(v, {"model", "value"}, "for failure model plastic_strain");
    f.value = m.get("value").in(ranges::kFailureStrain);
    return f;
  }
  const Map m(v, {"model", "d1", "d2", "d3", "d4", "d5"}, "for failure model johnson_cook");
  f.d1 = m.get("d1").in(ranges::kDamageConstant);
  f.d2 = m.get("d2").in(ranges::kDamageConstant);
  f.d3 = m.get("d3").in(ranges::kDamageConstant);
  const Value d4 = m.get("d4"), d5 = m.get("d5");
  f.d4 = d4.in(ranges::kDamageConstant);
  f.d5 = d5.in(ranges::kDamageConstant);
  if (model == "j2_plasticity" && f.d4 != 0)
    d4.fail("must be 0 on j2_plasticity, which has no reference strain rate (use johnson_cook)");
  if (model == "j2_plasticity" && f.d5 != 0)
    d5.fail("must be 0 on j2_plasticity, which has no temperature (use johnson_cook)");
  // eps_f at zero triaxiality must be positive: a material that breaks
  // under pure shear at its first plastic increment is a sign error.
  if (!(f.d1 + f.d2 > 0))
    m.get("d1").fail("d1 + d2 (the failure strain in pure shear) must be > 0, got d1 = " +
                     number_text(f.d1) + ", d2 = " + number_text(f.d2));
  return f;
}

const Names& model_keys(std::string_view model) {
  for (const ModelKeys& k : kModelKeys)
    if (k.model == model) return k.keys;
  throw std::logic_error("scene_loader: no keys for model " + std::string(model));
}

// The models (other than `model`) that take `key`, "" if none.
std::string models_with_key(std::string_view key, std::string_view model) {
  Names with;
  for (const ModelKeys& k : kModelKeys)
    if (k.model != model && contains(k.keys, key)) with.push_back(k.model);
  return with.empty() ? std::string() : yaml::join(with);
}

// density, young, poisson (elastic, linear_elastic, neo_hookean, j2_plasticity,
// johnson_cook).
void read_elastic_constants(MaterialDef& mat, const Map& m) {
  mat.density = m.get("density").in(ranges::kDensity);
  mat.young = m.get("young").in(ranges::kModulus);
  const Value nu = m.get("poisson");
  mat.poisson = nu.number();
  // nu = 0.5 is incompressible: no finite wave speed for an explicit step.
  if (!(mat.poisson > -1 && mat.poisson < 0.5)) nu.fail("must be in (-1, 0.5), got " + nu.scalar());
}

// The ranges include those of the constructors in materials/ (plasticity.hpp,
// rubber.hpp, material.hpp), so that a bad value is refused here with its
// line rather than later by the engine, and are physical (ranges.hpp).

// A flow stress (yield, A): a modulus in range, and at most young: above it
// the yield strain would pass 1, which no solid reaches (the theoretical
// strength of a crystal is about young / 10).
double read_flow_stress(const MaterialDef& mat, const Value& v) {
  const double s = v.in(ranges::kModulus);
  if (s > mat.young)
    v.fail("must be at most young (" + number_text(mat.young) +
           " Pa; a yield strain above 1 is not a solid's), got " + v.scalar());
  return s;
}

}  // namespace

void SceneReader::read_materials(const Value& v) {
  const Map materials = Map::any(v);
  for (const Map::Entry& entry : materials.entries()) {
    MaterialDef mat;
    mat.name = entry.key;
    mat.where = entry.value.where();
    // The model first: a model not implemented yet is named before its keys.
    const Map raw = Map::any(entry.value);
    mat.model = raw.get("model").choice("model", kModels, kModelsLater);
    const Names& keys = model_keys(mat.model);
    // The first key the model does not take: a key of another model is
    // named as such; any other is an unknown key (reported by Map below).
    for (const Map::Entry& e : raw.entries()) {
      if (contains(keys, e.key)) continue;
      if (e.key == "eos")
        e.value.fail("model '" + mat.model +
                     "' cannot take an eos: an equation of state replaces the pressure of a "
                     "model with a separate deviatoric part, j2_plasticity or johnson_cook");
      const std::string others = models_with_key(e.key, mat.model);
      if (!others.empty())
        e.value.fail("not a key of model '" + mat.model + "' (it is a key of " + others + "; " +
                     mat.model + " takes: " + yaml::join(Names(keys.begin() + 1, keys.end())) +
                     ")");
      break;
    }
    const Map m(entry.value, keys, "for model: " + mat.model);

    if (mat.model == "rigid") {
      mat.density = m.get("density").in(ranges::kDensity);
    } else if (mat.model == "elastic" || mat.model == "linear_elastic" ||
               mat.model == "neo_hookean") {
      // neo_hookean: mu, lambda of E and nu.
      read_elastic_constants(mat, m);
    } else if (mat.model == "j2_plasticity") {
      read_elastic_constants(mat, m);
      mat.yield = read_flow_stress(mat, m.get("yield"));
      if (auto x = m.find("hardening")) mat.hardening = x->in(ranges::kModulusOrZero);
    } else if (mat.model == "johnson_cook") {
      read_elastic_constants(mat, m);
      mat.A = read_flow_stress(mat, m.get("A"));
      mat.B = m.get("B").in(ranges::kModulusOrZero);
      mat.n = m.get("n").in(ranges::kExponent);
      mat.C = m.get("C").in(ranges::kRateSensitivity);
      mat.m = m.get("m").in(ranges::kExponent);
      if (auto x = m.find("reference_strain_rate"))
        mat.reference_strain_rate = x->in(ranges::kStrainRate);
      if (auto x = m.find("room_temperature")) mat.room_temperature = x->in(ranges::kTemperature);
      const Value melt = m.get("melt_temperature");
      mat.melt_temperature = melt.in(ranges::kTemperature);
      if (!(mat.melt_temperature > mat.room_temperature))
        melt.fail("must be above room_temperature (" + number_text(mat.room_temperature) +
                  (m.has("room_temperature") ? "" : ", the default") + "), got " + melt.scalar());
      mat.specific_heat = m.get("specific_heat").in(ranges::kSpecificHeat);
      if (auto x = m.find("taylor_quinney")) {
        mat.taylor_quinney = x->number();
        if (!(mat.taylor_quinney >= 0 && mat.taylor_quinney <= 1))
          x->fail("must be in [0, 1], got " + x->scalar());
      }
    } else if (mat.model == "mooney_rivlin") {
      mat.density = m.get("density").in(ranges::kDensity);
      mat.c10 = m.get("c10").in(ranges::kModulusOrZero);
      const Value c01 = m.get("c01");
      mat.c01 = c01.in(ranges::kModulusOrZero);
      if (!(mat.c10 + mat.c01 > 0))
        c01.fail("c10 + c01 must be > 0 (the shear modulus is 2 (c10 + c01)), got c10 = " +
                 number_text(mat.c10) + " and c01 = " + c01.scalar());
      mat.bulk = m.get("bulk").in(ranges::kModulus);
    } else {  // ogden
      mat.density = m.get("density").in(ranges::kDensity);
      const Value mu = m.get("mu");
      mat.mu = mu.numbers(1, 3);
      const std::size_t n = mat.mu.size();
      const Value alpha = m.get("alpha");
      if (!alpha.is_list() || alpha.items().size() != n)
        alpha.fail("expected a list of " + std::to_string(n) + " number" + (n == 1 ? "" : "s") +
                   " (as many as mu), got " + alpha.shown());
      mat.alpha = alpha.numbers(n, n);
      for (std::size_t k = 0; k < n; ++k) {
        if (mat.alpha[k] == 0) alpha.items()[k].fail("must not be 0");
        alpha.items()[k].in(ranges::kOgdenAlpha);
        mu.items()[k].in(ranges::kOgdenMu);
        if (!(mat.mu[k] * mat.alpha[k] > 0))
          mu.items()[k].fail(
              "mu * alpha must be > 0 for each term (Ogden's stability condition; leave out a "
              "term with mu = 0), got mu = " +
              mu.items()[k].scalar() + " and alpha = " + alpha.items()[k].scalar());
      }
      mat.bulk = m.get("bulk").in(ranges::kModulus);
    }
    if (auto x = m.find("eos")) mat.eos = read_eos(*x);
    if (auto x = m.find("failure")) mat.failure = read_failure(*x, mat.model);
    if (auto x = m.find("erosion")) {
      const Map er(*x, {"min_time_step"}, "for erosion");
      mat.erosion_where = x->where();
      mat.erosion_min_time_step = er.get("min_time_step").in(ranges::kErosionStep);
    }
    // formulation (j2_plasticity, johnson_cook, elastic; README.md, contract
    // additions): finite_strain (default) or hypoelastic, materials/plasticity.hpp
    // (elastic: engine/setup/materials.cpp).
    if (auto x = m.find("formulation")) {
      mat.formulation = x->choice("formulation", {"finite_strain", "hypoelastic"});
      if (mat.formulation == "hypoelastic" && mat.eos)
        x->fail(
            "formulation hypoelastic does not take an eos yet (the finite_strain "
            "formulation, the default, does)");
    }
    s_.materials.push_back(mat);
  }
}

}  // namespace impact::scene_reader
