// The plastic, rubber and linear models and the equation of state
// (scene/load_materials.cpp).
#include "scene/scene_fixture.hpp"

namespace impact::scene_test {
namespace {

// ------------------------------------------------ plastic and rubber models

// kMinimal with its material `steel` replaced by `block` (the lines of a
// block-style "  steel:" entry).
std::string with_material(const std::string& block) {
  return replaced(
      kMinimal, "  steel: {model: elastic, density: 7800, young: 210.0e9, poisson: 0.3}\n", block);
}

const std::string kJ2 = R"(  steel:
    model: j2_plasticity
    density: 8930
    young: 117.0e9
    poisson: 0.35
    yield: 400.0e6
    hardening: 100.0e6
)";

const std::string kJohnsonCook = R"(  steel:
    model: johnson_cook
    density: 7830
    young: 200.0e9
    poisson: 0.29
    A: 792.0e6
    B: 510.0e6
    n: 0.26
    C: 0.014
    m: 1.03
    reference_strain_rate: 2.0
    melt_temperature: 1793
    room_temperature: 300
    specific_heat: 477
    taylor_quinney: 0.85
)";

const std::string kMooneyRivlin = R"(  steel:
    model: mooney_rivlin
    density: 1100
    c10: 0.3e6
    c01: 0.1e6
    bulk: 1.0e9
)";

const std::string kOgden = R"(  steel:
    model: ogden
    density: 1100
    mu: [0.63e6, 0.0012e6, -0.01e6]
    alpha: [1.3, 5.0, -2.0]
    bulk: 2.0e9
)";

// The eos of a plastic model (README.md, contract additions).
const std::string kEos = "    eos: {model: mie_gruneisen, c0: 3940, s: 1.49, gamma0: 2.0}\n";

// linear_elastic (an addition to SCENE.md, README.md): the keys and ranges
// of elastic, and its own name in every message.
const std::string kLinear = R"(  steel:
    model: linear_elastic
    density: 2800
    young: 48.0e9
    poisson: 0.2
)";

TEST_F(SceneLoader, LinearElasticReadsTheKeysOfElastic) {
  const MaterialDef m = load_scene(write(with_material(kLinear))).materials.at(0);
  EXPECT_EQ(m.model, "linear_elastic");
  EXPECT_DOUBLE_EQ(m.density, 2800);
  EXPECT_DOUBLE_EQ(m.young, 48.0e9);
  EXPECT_DOUBLE_EQ(m.poisson, 0.2);
  // Chosen by --set on an elastic scene, as the Hertz tests do.
  const SceneDef set = load_scene(write(kMinimal), {"materials.steel.model=linear_elastic"});
  EXPECT_EQ(set.materials.at(0).model, "linear_elastic");

  const std::string nu = with_material(replaced(kLinear, "poisson: 0.2", "poisson: 0.5"));
  EXPECT_ERROR(error_of(nu), at(line_with(nu, "poisson")) + "materials.steel.poisson: ",
               "must be in (-1, 0.5), got 0.5");
  const std::string rho = with_material(replaced(kLinear, "density: 2800", "density: 0"));
  EXPECT_ERROR(error_of(rho), at(line_with(rho, "density")) + "materials.steel.density: ",
               "must be in [0.001, 1e+08] kg/m^3 (from below any gas to 1e8), got 0");
  const std::string young = with_material(replaced(kLinear, "young: 48.0e9", "young: -1"));
  EXPECT_ERROR(error_of(young), at(line_with(young, "young")) + "materials.steel.young: ",
               "must be in [1, 1e+13] Pa (from 1 Pa to ten times diamond's modulus), got -1");
  const std::string no_young = with_material(replaced(kLinear, "    young: 48.0e9\n", ""));
  EXPECT_ERROR(error_of(no_young), at(line_with(no_young, "steel:")) + "materials.steel.young: ",
               "missing required key for model: linear_elastic");
  const std::string yield = with_material(kLinear + "    yield: 4.0e8\n");
  EXPECT_ERROR(error_of(yield), at(line_with(yield, "yield")) + "materials.steel.yield: ",
               "not a key of model 'linear_elastic' (it is a key of j2_plasticity; "
               "linear_elastic takes: density, young, poisson, erosion)");
  const std::string typo = with_material(replaced(kLinear, "poisson: 0.2", "poison: 0.2"));
  EXPECT_ERROR(error_of(typo), at(line_with(typo, "poison")) + "materials.steel.poison: ",
               "unknown key for model: linear_elastic (did you mean 'poisson'?)");
  const std::string eos = with_material(kLinear + kEos);
  EXPECT_ERROR(error_of(eos), at(line_with(eos, "eos:")) + "materials.steel.eos: ",
               "model 'linear_elastic' cannot take an eos");
  const std::string spelled = with_material(replaced(kLinear, "linear_elastic", "linear_elastc"));
  EXPECT_ERROR(error_of(spelled), at(line_with(spelled, "model:")) + "materials.steel.model: ",
               "unknown model 'linear_elastc' (did you mean 'linear_elastic'?)");
}

TEST_F(SceneLoader, J2PlasticityReadsItsKeys) {
  const SceneDef s = load_scene(write(with_material(kJ2)));
  ASSERT_EQ(s.materials.size(), 1u);
  const MaterialDef& m = s.materials[0];
  EXPECT_EQ(m.model, "j2_plasticity");
  EXPECT_DOUBLE_EQ(m.density, 8930);
  EXPECT_DOUBLE_EQ(m.young, 117.0e9);
  EXPECT_DOUBLE_EQ(m.poisson, 0.35);
  EXPECT_DOUBLE_EQ(m.yield, 400.0e6);
  EXPECT_DOUBLE_EQ(m.hardening, 100.0e6);
  // hardening defaults to 0 (perfectly plastic).
  const SceneDef p =
      load_scene(write(with_material(replaced(kJ2, "    hardening: 100.0e6\n", ""))));
  EXPECT_DOUBLE_EQ(p.materials[0].hardening, 0);
  EXPECT_DOUBLE_EQ(p.materials[0].yield, 400.0e6);
}

TEST_F(SceneLoader, J2PlasticityRefusesOutOfRangeValues) {
  const std::string yield0 = with_material(replaced(kJ2, "yield: 400.0e6", "yield: 0"));
  EXPECT_ERROR(error_of(yield0), at(line_with(yield0, "yield")) + "materials.steel.yield: ",
               "must be in [1, 1e+13] Pa (from 1 Pa to ten times diamond's modulus), got 0");
  const std::string soft = with_material(replaced(kJ2, "hardening: 100.0e6", "hardening: -1"));
  EXPECT_ERROR(error_of(soft), at(line_with(soft, "hardening")) + "materials.steel.hardening: ",
               "must be in [0, 1e+13] Pa (from 0 to ten times diamond's modulus), got -1");
  const std::string nu = with_material(replaced(kJ2, "poisson: 0.35", "poisson: 0.5"));
  EXPECT_ERROR(error_of(nu), at(line_with(nu, "poisson")) + "materials.steel.poisson: ",
               "must be in (-1, 0.5), got 0.5");
  const std::string no_yield = with_material(replaced(kJ2, "    yield: 400.0e6\n", ""));
  EXPECT_ERROR(error_of(no_yield), at(line_with(no_yield, "steel:")) + "materials.steel.yield: ",
               "missing required key for model: j2_plasticity");
}

TEST_F(SceneLoader, JohnsonCookReadsItsKeys) {
  const SceneDef s = load_scene(write(with_material(kJohnsonCook)));
  const MaterialDef& m = s.materials.at(0);
  EXPECT_EQ(m.model, "johnson_cook");
  EXPECT_DOUBLE_EQ(m.density, 7830);
  EXPECT_DOUBLE_EQ(m.young, 200.0e9);
  EXPECT_DOUBLE_EQ(m.poisson, 0.29);
  EXPECT_DOUBLE_EQ(m.A, 792.0e6);
  EXPECT_DOUBLE_EQ(m.B, 510.0e6);
  EXPECT_DOUBLE_EQ(m.n, 0.26);
  EXPECT_DOUBLE_EQ(m.C, 0.014);
  EXPECT_DOUBLE_EQ(m.m, 1.03);
  EXPECT_DOUBLE_EQ(m.reference_strain_rate, 2.0);
  EXPECT_DOUBLE_EQ(m.melt_temperature, 1793);
  EXPECT_DOUBLE_EQ(m.room_temperature, 300);
  EXPECT_DOUBLE_EQ(m.specific_heat, 477);
  EXPECT_DOUBLE_EQ(m.taylor_quinney, 0.85);
  // The defaults of reference_strain_rate, room_temperature and taylor_quinney.
  std::string bare = replaced(kJohnsonCook, "    reference_strain_rate: 2.0\n", "");
  bare = replaced(bare, "    room_temperature: 300\n", "");
  bare = replaced(bare, "    taylor_quinney: 0.85\n", "");
  const MaterialDef d = load_scene(write(with_material(bare))).materials.at(0);
  EXPECT_DOUBLE_EQ(d.reference_strain_rate, 1.0);
  EXPECT_DOUBLE_EQ(d.room_temperature, 293.15);
  EXPECT_DOUBLE_EQ(d.taylor_quinney, 0.9);
  EXPECT_DOUBLE_EQ(d.A, 792.0e6);
  // B = 0 and C = 0 are allowed (no hardening, no rate effect), and so are
  // taylor_quinney 0 and 1 and room_temperature 0.
  std::string edges = replaced(kJohnsonCook, "B: 510.0e6", "B: 0");
  edges = replaced(edges, "C: 0.014", "C: 0");
  edges = replaced(edges, "taylor_quinney: 0.85", "taylor_quinney: 1");
  edges = replaced(edges, "room_temperature: 300", "room_temperature: 0");
  const MaterialDef e = load_scene(write(with_material(edges))).materials.at(0);
  EXPECT_DOUBLE_EQ(e.B, 0);
  EXPECT_DOUBLE_EQ(e.C, 0);
  EXPECT_DOUBLE_EQ(e.taylor_quinney, 1);
  EXPECT_DOUBLE_EQ(e.room_temperature, 0);
}

TEST_F(SceneLoader, JohnsonCookRefusesOutOfRangeValues) {
  struct Case {
    std::string from, to, key, gist;
  };
  const std::vector<Case> cases{
      {"A: 792.0e6", "A: 0", "A",
       "must be in [1, 1e+13] Pa (from 1 Pa to ten times diamond's modulus), got 0"},
      {"B: 510.0e6", "B: -1", "B",
       "must be in [0, 1e+13] Pa (from 0 to ten times diamond's modulus), got -1"},
      {"n: 0.26", "n: 0", "n", "must be in (0, 10] (exponents of real fits are 0.1 to 1.5), got 0"},
      {"C: 0.014", "C: -0.1", "C", "must be in [0, 1] (fits give 0.001 to 0.1), got -0.1"},
      {"m: 1.03", "m: -1", "m",
       "must be in (0, 10] (exponents of real fits are 0.1 to 1.5), got -1"},
      {"reference_strain_rate: 2.0", "reference_strain_rate: 0", "reference_strain_rate",
       "must be in [1e-12, 1e+12] 1/s (from creep to shock rates), got 0"},
      {"room_temperature: 300", "room_temperature: -1", "room_temperature",
       "must be in [0, 10000] K (from 0 K to above any melting point), got -1"},
      {"melt_temperature: 1793", "melt_temperature: 300", "melt_temperature",
       "must be above room_temperature (300), got 300"},
      {"specific_heat: 477", "specific_heat: 0", "specific_heat",
       "must be in [1, 1e+06] J/(kg K) (real ones are 100 to 14300), got 0"},
      {"taylor_quinney: 0.85", "taylor_quinney: 1.5", "taylor_quinney",
       "must be in [0, 1], got 1.5"},
      {"taylor_quinney: 0.85", "taylor_quinney: -0.1", "taylor_quinney",
       "must be in [0, 1], got -0.1"},
      {"young: 200.0e9", "young: -1", "young",
       "must be in [1, 1e+13] Pa (from 1 Pa to ten times diamond's modulus), got -1"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.to);
    const std::string scene = with_material(replaced(kJohnsonCook, c.from, c.to));
    // (The indent keeps "n: 0" from matching "poisson: 0.29".)
    EXPECT_ERROR(error_of(scene),
                 at(line_with(scene, "    " + c.to)) + "materials.steel." + c.key + ": ", c.gist);
  }
  // Against the default room temperature, said to be the default.
  const std::string cold =
      with_material(replaced(replaced(kJohnsonCook, "    room_temperature: 300\n", ""),
                             "melt_temperature: 1793", "melt_temperature: 250"));
  EXPECT_ERROR(error_of(cold),
               at(line_with(cold, "melt_temperature")) + "materials.steel.melt_temperature: ",
               "must be above room_temperature (293.15, the default), got 250");
}

TEST_F(SceneLoader, EosReadsItsKeysOnBothPlasticModels) {
  const MaterialDef j2 = load_scene(write(with_material(kJ2 + kEos))).materials.at(0);
  ASSERT_TRUE(j2.eos.has_value());
  EXPECT_EQ(j2.eos->model, "mie_gruneisen");
  EXPECT_DOUBLE_EQ(j2.eos->c0, 3940);
  EXPECT_DOUBLE_EQ(j2.eos->s, 1.49);
  EXPECT_DOUBLE_EQ(j2.eos->gamma0, 2.0);
  EXPECT_EQ(j2.eos->where.key, "materials.steel.eos");
  const MaterialDef jc = load_scene(write(with_material(kJohnsonCook + kEos))).materials.at(0);
  ASSERT_TRUE(jc.eos.has_value());
  EXPECT_DOUBLE_EQ(jc.eos->c0, 3940);
  // Without the key, no eos; s = 0 and gamma0 = 0 are allowed.
  EXPECT_FALSE(load_scene(write(with_material(kJ2))).materials.at(0).eos.has_value());
  const std::string edges =
      with_material(kJ2 + replaced(replaced(kEos, "s: 1.49", "s: 0"), "gamma0: 2.0", "gamma0: 0"));
  const MaterialDef e = load_scene(write(edges)).materials.at(0);
  EXPECT_DOUBLE_EQ(e.eos->s, 0);
  EXPECT_DOUBLE_EQ(e.eos->gamma0, 0);
  // --set reaches into it.
  const MaterialDef over =
      load_scene(write(with_material(kJ2 + kEos)), {"materials.steel.eos.c0=4000"}).materials.at(0);
  EXPECT_DOUBLE_EQ(over.eos->c0, 4000);
}

TEST_F(SceneLoader, EosRefusesBadValuesUnknownKeysAndOtherModels) {
  struct Case {
    std::string from, to, key, gist;
  };
  const std::vector<Case> cases{
      {"c0: 3940", "c0: 0", "c0",
       "must be in (0, 100000] m/s (the fastest, diamond's, is 12 km/s), got 0"},
      {"c0: 3940", "c0: -3940", "c0",
       "must be in (0, 100000] m/s (the fastest, diamond's, is 12 km/s), got -3940"},
      {"s: 1.49", "s: -1", "s", "must be in [0, 10] (tabulated slopes are 0.5 to 3), got -1"},
      {"gamma0: 2.0", "gamma0: -2", "gamma0",
       "must be in [0, 10] (tabulated values are 0.5 to 3), got -2"},
      {"gamma0: 2.0", "gamma0: abc", "gamma0", "expected a number"},
      {"gamma0: 2.0", "gama0: 2.0", "gama0", "unknown key for eos (did you mean 'gamma0'?)"},
      {"model: mie_gruneisen", "model: gruneisen", "model", "unknown eos model 'gruneisen'"},
      {", gamma0: 2.0", "", "gamma0", "missing required key for eos"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.to);
    const std::string scene = with_material(kJ2 + replaced(kEos, c.from, c.to));
    EXPECT_ERROR(error_of(scene),
                 at(line_with(scene, "eos:")) + "materials.steel.eos." + c.key + ": ", c.gist);
  }
  // Not a map.
  const std::string scalar = with_material(kJ2 + "    eos: mie_gruneisen\n");
  EXPECT_ERROR(error_of(scalar),
               at(line_with(scalar, "eos:")) + "materials.steel.eos: ", "expected a map");
  // A model without a separate deviatoric part cannot take it.
  const std::string elastic =
      replaced(kMinimal, "  steel: {model: elastic, density: 7800, young: 210.0e9, poisson: 0.3}\n",
               "  steel:\n    model: elastic\n    density: 7800\n    young: 210.0e9\n"
               "    poisson: 0.3\n" +
                   kEos);
  EXPECT_ERROR(error_of(elastic), at(line_with(elastic, "eos:")) + "materials.steel.eos: ",
               "model 'elastic' cannot take an eos");
  const std::string rubber = with_material(kMooneyRivlin + kEos);
  EXPECT_ERROR(error_of(rubber), at(line_with(rubber, "eos:")) + "materials.steel.eos: ",
               "j2_plasticity or johnson_cook");
}

TEST_F(SceneLoader, MooneyRivlinReadsItsKeysAndRanges) {
  const MaterialDef m = load_scene(write(with_material(kMooneyRivlin))).materials.at(0);
  EXPECT_EQ(m.model, "mooney_rivlin");
  EXPECT_DOUBLE_EQ(m.density, 1100);
  EXPECT_DOUBLE_EQ(m.c10, 0.3e6);
  EXPECT_DOUBLE_EQ(m.c01, 0.1e6);
  EXPECT_DOUBLE_EQ(m.bulk, 1.0e9);
  // One of the two may be 0 (c01 = 0 is neo-Hookean).
  const MaterialDef nh =
      load_scene(write(with_material(replaced(kMooneyRivlin, "c01: 0.1e6", "c01: 0"))))
          .materials.at(0);
  EXPECT_DOUBLE_EQ(nh.c01, 0);

  const std::string neg = with_material(replaced(kMooneyRivlin, "c10: 0.3e6", "c10: -1"));
  EXPECT_ERROR(error_of(neg), at(line_with(neg, "c10")) + "materials.steel.c10: ",
               "must be in [0, 1e+13] Pa (from 0 to ten times diamond's modulus), got -1");
  const std::string neg01 = with_material(replaced(kMooneyRivlin, "c01: 0.1e6", "c01: -1"));
  EXPECT_ERROR(error_of(neg01), at(line_with(neg01, "c01")) + "materials.steel.c01: ",
               "must be in [0, 1e+13] Pa (from 0 to ten times diamond's modulus), got -1");
  const std::string zero = with_material(
      replaced(replaced(kMooneyRivlin, "c10: 0.3e6", "c10: 0"), "c01: 0.1e6", "c01: 0"));
  EXPECT_ERROR(error_of(zero),
               at(line_with(zero, "c01")) + "materials.steel.c01: ", "c10 + c01 must be > 0");
  const std::string bulk = with_material(replaced(kMooneyRivlin, "bulk: 1.0e9", "bulk: 0"));
  EXPECT_ERROR(error_of(bulk), at(line_with(bulk, "bulk")) + "materials.steel.bulk: ",
               "must be in [1, 1e+13] Pa (from 1 Pa to ten times diamond's modulus), got 0");
  const std::string no_c01 = with_material(replaced(kMooneyRivlin, "    c01: 0.1e6\n", ""));
  EXPECT_ERROR(error_of(no_c01), at(line_with(no_c01, "steel:")) + "materials.steel.c01: ",
               "missing required key for model: mooney_rivlin");
}

TEST_F(SceneLoader, OgdenReadsItsKeysAndRanges) {
  const MaterialDef m = load_scene(write(with_material(kOgden))).materials.at(0);
  EXPECT_EQ(m.model, "ogden");
  EXPECT_DOUBLE_EQ(m.density, 1100);
  EXPECT_EQ(m.mu, (std::vector<double>{0.63e6, 0.0012e6, -0.01e6}));
  EXPECT_EQ(m.alpha, (std::vector<double>{1.3, 5.0, -2.0}));
  EXPECT_DOUBLE_EQ(m.bulk, 2.0e9);
  const MaterialDef one =
      load_scene(
          write(with_material(replaced(replaced(kOgden, "[0.63e6, 0.0012e6, -0.01e6]", "[0.6e6]"),
                                       "[1.3, 5.0, -2.0]", "[2]"))))
          .materials.at(0);
  EXPECT_EQ(one.mu, (std::vector<double>{0.6e6}));
  EXPECT_EQ(one.alpha, (std::vector<double>{2}));

  const std::string mismatch = with_material(replaced(kOgden, "[1.3, 5.0, -2.0]", "[1.3, 5.0]"));
  EXPECT_ERROR(error_of(mismatch), at(line_with(mismatch, "alpha")) + "materials.steel.alpha: ",
               "expected a list of 3 numbers (as many as mu), got a list of 2");
  const std::string four =
      with_material(replaced(kOgden, "[0.63e6, 0.0012e6, -0.01e6]", "[1, 2, 3, 4]"));
  EXPECT_ERROR(error_of(four), at(line_with(four, "mu:")) + "materials.steel.mu: ",
               "expected a list of 1 to 3 numbers, got a list of 4");
  const std::string none = with_material(replaced(kOgden, "[0.63e6, 0.0012e6, -0.01e6]", "[]"));
  EXPECT_ERROR(error_of(none), at(line_with(none, "mu:")) + "materials.steel.mu: ",
               "expected a list of 1 to 3 numbers");
  const std::string alpha0 = with_material(replaced(kOgden, "[1.3, 5.0, -2.0]", "[1.3, 0, -2.0]"));
  EXPECT_ERROR(error_of(alpha0),
               at(line_with(alpha0, "alpha")) + "materials.steel.alpha.1: ", "must not be 0");
  const std::string unstable =
      with_material(replaced(kOgden, "[1.3, 5.0, -2.0]", "[1.3, 5.0, 2.0]"));
  EXPECT_ERROR(error_of(unstable), at(line_with(unstable, "mu:")) + "materials.steel.mu.2: ",
               "mu * alpha must be > 0 for each term");
  const std::string bulk = with_material(replaced(kOgden, "bulk: 2.0e9", "bulk: -2"));
  EXPECT_ERROR(error_of(bulk), at(line_with(bulk, "bulk")) + "materials.steel.bulk: ",
               "must be in [1, 1e+13] Pa (from 1 Pa to ten times diamond's modulus), got -2");
  const std::string text = with_material(replaced(kOgden, "[1.3, 5.0, -2.0]", "[1.3, five, -2.0]"));
  EXPECT_ERROR(error_of(text), at(line_with(text, "alpha")) + "materials.steel.alpha.1: ",
               "expected a number, got 'five'");
}

TEST_F(SceneLoader, AKeyOfAnotherModelIsNamedAsSuch) {
  const std::string elastic_yield =
      replaced(kMinimal, "poisson: 0.3}", "poisson: 0.3, yield: 4.0e8}");
  EXPECT_ERROR(error_of(elastic_yield),
               at(line_with(elastic_yield, "yield")) + "materials.steel.yield: ",
               "not a key of model 'elastic' (it is a key of j2_plasticity; elastic takes: "
               "density, young, poisson, formulation, erosion)");
  const std::string ogden_young = with_material(replaced(kOgden, "bulk: 2.0e9", "young: 1.0e6"));
  EXPECT_ERROR(error_of(ogden_young),
               at(line_with(ogden_young, "young")) + "materials.steel.young: ",
               "not a key of model 'ogden' (it is a key of elastic, linear_elastic, neo_hookean, "
               "j2_plasticity, "
               "johnson_cook");
  const std::string j2_bulk = with_material(replaced(kJ2, "hardening: 100.0e6", "bulk: 1.0e9"));
  EXPECT_ERROR(error_of(j2_bulk), at(line_with(j2_bulk, "bulk")) + "materials.steel.bulk: ",
               "not a key of model 'j2_plasticity' (it is a key of mooney_rivlin, ogden");
  const std::string mr_A =
      with_material(replaced(kMooneyRivlin, "bulk: 1.0e9", "bulk: 1.0e9\n    A: 1"));
  EXPECT_ERROR(error_of(mr_A), at(line_with(mr_A, "A: 1")) + "materials.steel.A: ",
               "not a key of model 'mooney_rivlin' (it is a key of johnson_cook");
  // A key of no model is still an unknown key, with a suggestion.
  const std::string typo = with_material(replaced(kJ2, "yield: 400.0e6", "yeld: 400.0e6"));
  EXPECT_ERROR(error_of(typo), at(line_with(typo, "yeld")) + "materials.steel.yeld: ",
               "unknown key for model: j2_plasticity (did you mean 'yield'?)");
}

// formulation: finite_strain (default) | hypoelastic on the two plastic
// models and on elastic (README.md, contract additions); hypoelastic with
// an eos refused; linear_elastic has no formulation.
TEST_F(SceneLoader, FormulationReadsItsTwoValuesAndRefusesOthers) {
  EXPECT_EQ(load_scene(write(with_material(kJ2))).materials.at(0).formulation, "finite_strain");
  const std::string hypo = "    formulation: hypoelastic\n";
  EXPECT_EQ(load_scene(write(with_material(kJ2 + hypo))).materials.at(0).formulation,
            "hypoelastic");
  EXPECT_EQ(load_scene(write(with_material(kJohnsonCook + hypo))).materials.at(0).formulation,
            "hypoelastic");
  EXPECT_EQ(load_scene(write(with_material("  steel:\n    model: elastic\n    density: 7800\n"
                                           "    young: 210.0e9\n    poisson: 0.3\n" +
                                           hypo)))
                .materials.at(0)
                .formulation,
            "hypoelastic");
  const std::string bad = with_material(kJ2 + "    formulation: lagrangian\n");
  EXPECT_ERROR(error_of(bad), at(line_with(bad, "formulation:")) + "materials.steel.formulation: ",
               "unknown formulation 'lagrangian'");
  const std::string with_eos = with_material(kJ2 + kEos + hypo);
  EXPECT_ERROR(error_of(with_eos),
               at(line_with(with_eos, "formulation:")) + "materials.steel.formulation: ",
               "formulation hypoelastic does not take an eos yet");
  const std::string elastic = with_material(kLinear + hypo);
  EXPECT_ERROR(error_of(elastic),
               at(line_with(elastic, "formulation:")) + "materials.steel.formulation: ",
               "not a key of model 'linear_elastic'");
}


// failure and erosion (README "Failure and erosion", contract additions).
TEST_F(SceneLoader, FailureAndErosionReadTheirKeysAndRefuseBadOnes) {
  const SceneDef ps = load_scene(
      write(with_material(kJ2 + "    failure: {model: plastic_strain, value: 0.8}\n")));
  ASSERT_TRUE(ps.materials[0].failure.has_value());
  EXPECT_EQ(ps.materials[0].failure->model, "plastic_strain");
  EXPECT_DOUBLE_EQ(ps.materials[0].failure->value, 0.8);
  EXPECT_DOUBLE_EQ(ps.materials[0].erosion_min_time_step, 0);
  const std::string jc_failure =
      "    failure: {model: johnson_cook, d1: 0.05, d2: 3.44, d3: -2.12, d4: 0.002, d5: 0.61}\n"
      "    erosion: {min_time_step: 1.0e-9}\n";
  const MaterialDef jc = load_scene(write(with_material(kJohnsonCook + jc_failure))).materials[0];
  ASSERT_TRUE(jc.failure.has_value());
  EXPECT_EQ(jc.failure->model, "johnson_cook");
  EXPECT_DOUBLE_EQ(jc.failure->d1, 0.05);
  EXPECT_DOUBLE_EQ(jc.failure->d2, 3.44);
  EXPECT_DOUBLE_EQ(jc.failure->d3, -2.12);
  EXPECT_DOUBLE_EQ(jc.failure->d4, 0.002);
  EXPECT_DOUBLE_EQ(jc.failure->d5, 0.61);
  EXPECT_DOUBLE_EQ(jc.erosion_min_time_step, 1.0e-9);
  // erosion alone on an elastic model.
  const SceneDef el = load_scene(write(replaced(kMinimal, "poisson: 0.3}",
                                                 "poisson: 0.3, erosion: {min_time_step: 1.0e-9}}")));
  EXPECT_DOUBLE_EQ(el.materials[0].erosion_min_time_step, 1.0e-9);

  const std::string on_elastic = replaced(
      kMinimal, "poisson: 0.3}", "poisson: 0.3, failure: {model: plastic_strain, value: 0.8}}");
  EXPECT_ERROR(error_of(on_elastic), at(line_with(on_elastic, "failure")) + "materials.steel.failure: ",
               "not a key of model 'elastic' (it is a key of j2_plasticity, johnson_cook;");
  const std::string zero = with_material(kJ2 + "    failure: {model: plastic_strain, value: 0}\n");
  EXPECT_ERROR(error_of(zero), at(line_with(zero, "failure")) + "materials.steel.failure.value: ",
               "must be in [0.0001, 100]");
  const std::string model = with_material(kJ2 + "    failure: {model: strain, value: 0.5}\n");
  EXPECT_ERROR(error_of(model), at(line_with(model, "failure")) + "materials.steel.failure.model: ",
               "unknown failure model 'strain'");
  const std::string mixed =
      with_material(kJ2 + "    failure: {model: plastic_strain, value: 0.5, d1: 0.1}\n");
  EXPECT_ERROR(error_of(mixed), at(line_with(mixed, "failure")) + "materials.steel.failure.d1: ",
               "unknown key for failure model plastic_strain");
  const std::string missing = with_material(
      kJohnsonCook + "    failure: {model: johnson_cook, d1: 0.05, d2: 3.44, d3: -2.12, d4: 0}\n");
  EXPECT_ERROR(error_of(missing), at(line_with(missing, "failure")) + "materials.steel.failure.d5: ",
               "missing required key for failure model johnson_cook");
  const std::string rate = with_material(
      kJ2 + "    failure: {model: johnson_cook, d1: 0.05, d2: 3.44, d3: -2.12, d4: 0.002, d5: 0}\n");
  EXPECT_ERROR(error_of(rate), at(line_with(rate, "failure")) + "materials.steel.failure.d4: ",
               "must be 0 on j2_plasticity, which has no reference strain rate");
  const std::string shear = with_material(
      kJohnsonCook + "    failure: {model: johnson_cook, d1: -0.5, d2: 0.2, d3: -2, d4: 0, d5: 0}\n");
  EXPECT_ERROR(error_of(shear), at(line_with(shear, "failure")) + "materials.steel.failure.d1: ",
               "d1 + d2 (the failure strain in pure shear) must be > 0");
  const std::string step = with_material(kJ2 + "    erosion: {min_time_step: 0}\n");
  EXPECT_ERROR(error_of(step), at(line_with(step, "erosion")) + "materials.steel.erosion.min_time_step: ",
               "must be in (1e-18, 1] s");
  const std::string rigid = replaced(kMinimal, "{model: elastic, density: 7800, young: 210.0e9, poisson: 0.3}",
                                     "{model: rigid, density: 7800, erosion: {min_time_step: 1.0e-9}}");
  EXPECT_ERROR(error_of(rigid), at(line_with(rigid, "erosion")) + "materials.steel.erosion: ",
               "not a key of model 'rigid'");
}

}  // namespace
}  // namespace impact::scene_test
