// load_scene(): the scene of ../shared/SCENE.md, key by key, into a SceneDef.
// yaml_reader does the generic part (types, unknown and missing keys, lines,
// --set); this file says what each key means, its range and how keys depend
// on each other: the dimension decides vector lengths, elements and mesh
// generators; material, body and contact names must exist.
//
// Defaults where SCENE.md is silent: dimension 3d, element hex8 (3d) or
// quad4 (2D), hourglass viscous 0.1, time_step cfl 0.9, bulk viscosity
// 0.06 / 1.5, contact method bipotential with friction 0, surface motion
// fixed, shape inside: false (bodies outside a sphere or cylinder), a
// cylinder's or parabolic cylinder's axis z in 2D, output dir "out" (as
// written, not resolved), 20 frames, fields [displacement, velocity,
// stress], history_interval end_time / 200; j2_plasticity hardening 0;
// johnson_cook reference_strain_rate 1 /s, room_temperature 293.15 K,
// taylor_quinney 0.9 (SCENE.md lists these keys without defaults). A
// relative mesh.file is resolved against the scene file's folder.
#include "scene/scene_loader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "scene/yaml_reader.hpp"

namespace impact {
namespace {

using yaml::Map;
using yaml::Names;
using yaml::Value;

const Names kRootKeys{"title",     "dimension", "thickness",           "end_time",
                      "time_step", "gravity",   "bulk_viscosity",      "materials",
                      "bodies",    "contacts",  "boundary_conditions", "output"};
// linear_elastic: an addition to SCENE.md's list (README.md).
const Names kModels{"elastic", "linear_elastic", "neo_hookean",  "mooney_rivlin",
                    "ogden",   "j2_plasticity",  "johnson_cook", "rigid"};
const Names kModelsLater{};
// Every generator's keys: an error next to mesh.file.
const Names kGeneratorKeys{"size", "cells", "origin", "radius", "length", "axis", "half"};
const Names kElements{"hex8", "hex8_full", "tet4", "quad4", "tri3"};
const Names kElementsLater{"rod"};
const Names kFields{"displacement",   "velocity",    "acceleration", "stress",   "contact_force",
                    "plastic_strain", "temperature", "von_mises",    "pressure", "body"};
const Names kBodyQuantities{"bbox", "velocity", "position", "energy", "angular_velocity"};
const Names kPairQuantities{"normal_force", "tangential_force"};

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

bool contains(const Names& names, std::string_view s) {
  return std::find(names.begin(), names.end(), s) != names.end();
}

// Body names become history columns ("bar.vx", "bar~wall.fn") and file names.
bool is_plain_name(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

bool same_pair(const std::string& a1, const std::string& b1, const std::string& a2,
               const std::string& b2) {
  return (a1 == a2 && b1 == b2) || (a1 == b2 && b1 == a2);
}

class SceneReader {
 public:
  explicit SceneReader(SceneDef& scene) : s_(scene) {}
  void read(const Value& root);

 private:
  bool planar() const { return s_.dimension != Dimension::three_d; }
  std::string dimension_name() const;
  Vec3 vector(const Value& v) const;
  Vec3 unit_vector(const Value& v) const;
  Vec3 axis_direction(const Value& v) const;
  Vec3 box_corner(const Value& v) const;
  const BodyDef& body_named(const Value& v) const;

  void read_time_step(const Map& root);
  void read_bulk_viscosity(const Map& root);
  void read_materials(const Value& v);
  BodyDef read_body(const Value& v);
  void read_deformable(BodyDef& b, const Value& v);
  void read_rigid(BodyDef& b, const Value& v);
  void read_body_material(BodyDef& b, const Value& material);
  void read_mesh(BodyDef& b, const Value& v);
  void read_mesh_file(MeshDef& mesh, const Map& raw, const Value& file);
  void read_hourglass(BodyDef& b, const Map& body);
  void read_angular_velocity(BodyDef& b, const Value& v);
  void check_axisymmetric_placement(const BodyDef& b, const Value& mesh);
  void read_surface(BodyDef& b, const Value& v);
  void read_shape(ShapeDef& shape, const Map::Entry& entry);
  ContactDef read_contact(const Value& v);
  BoundaryConditionDef read_boundary_condition(const Value& v);
  void read_output(const Map& root);
  ProbeDef read_probe(const Value& v);

  SceneDef& s_;
};

void SceneReader::read(const Value& root_value) {
  const Map root(root_value, kRootKeys);
  if (auto v = root.find("title")) s_.title = v->text();
  // The dimension first: it decides how every vector below is read.
  if (auto v = root.find("dimension")) {
    const std::string d = v->choice("dimension", {"3d", "plane_strain", "axisymmetric"});
    s_.dimension = d == "3d"             ? Dimension::three_d
                   : d == "plane_strain" ? Dimension::plane_strain
                                         : Dimension::axisymmetric;
  }
  if (auto v = root.find("thickness")) {
    if (s_.dimension != Dimension::plane_strain)
      v->fail("only for dimension: plane_strain (this scene is " + dimension_name() + ")");
    s_.thickness = v->positive();
  }
  s_.end_time = root.get("end_time").positive();
  read_time_step(root);
  read_bulk_viscosity(root);
  if (auto v = root.find("gravity")) {
    s_.gravity = vector(*v);
    if (s_.dimension == Dimension::axisymmetric && s_.gravity.x() != 0)
      v->fail("in an axisymmetric scene gravity is along the axis: [0, gy]");
  }
  if (auto v = root.find("materials")) read_materials(*v);

  const Value bodies = root.get("bodies");
  for (const Value& item : bodies.items()) s_.bodies.push_back(read_body(item));
  if (s_.bodies.empty()) bodies.fail("list at least one body");
  if (auto v = root.find("contacts"))
    for (const Value& item : v->items()) s_.contacts.push_back(read_contact(item));
  if (auto v = root.find("boundary_conditions"))
    for (const Value& item : v->items())
      s_.boundary_conditions.push_back(read_boundary_condition(item));
  read_output(root);
}

std::string SceneReader::dimension_name() const {
  switch (s_.dimension) {
    case Dimension::three_d:
      return "3d";
    case Dimension::plane_strain:
      return "plane_strain";
    case Dimension::axisymmetric:
      return "axisymmetric";
  }
  return "?";
}

// [x, y, z] in 3d; [x, y] or [x, y, 0] in a 2D scene.
Vec3 SceneReader::vector(const Value& v) const {
  const std::size_t n = v.is_list() ? v.items().size() : 0;
  if (!planar() && n != 3) v.fail("expected [x, y, z] (3 numbers in a 3d scene), got " + v.shown());
  if (planar() && n != 2 && n != 3)
    v.fail("expected [x, y] or [x, y, 0] in a " + dimension_name() + " scene, got " + v.shown());
  const std::vector<double> x = v.numbers(n, n);
  if (n == 3 && planar() && x[2] != 0)
    v.items()[2].fail("must be 0 in a " + dimension_name() +
                      " scene (z is out of the plane), got " + v.items()[2].scalar());
  return {x[0], x[1], n == 3 ? x[2] : 0.0};
}

Vec3 SceneReader::unit_vector(const Value& v) const {
  const Vec3 x = vector(v);
  if (!(x.norm() > 0)) v.fail("must not be zero (it is a direction)");
  return x.normalized();
}

// The generator of a cylinder or parabolic cylinder: x | y | z or
// [ax, ay, az] (always 3 numbers: in 2D it is out of the plane), unit after
// reading. In a 2D scene it must be z: the shape is then its section, a
// circle or a parabola in the plane.
Vec3 SceneReader::axis_direction(const Value& v) const {
  Vec3 a;
  if (v.is_scalar()) {
    a = Vec3::Unit(v.choice("axis", {"x", "y", "z"})[0] - 'x');
  } else {
    if (!v.is_list() || v.items().size() != 3)
      v.fail("expected x | y | z or [ax, ay, az], got " + v.shown());
    const std::vector<double> c = v.numbers(3, 3);
    a = Vec3(c[0], c[1], c[2]);
    if (!(a.norm() > 0)) v.fail("must not be zero (it is a direction)");
    a.normalize();
  }
  if (planar() && (a.x() != 0 || a.y() != 0))
    v.fail(std::string(s_.dimension == Dimension::axisymmetric ? "in an " : "in a ") +
           dimension_name() +
           " scene the axis is z, out of the plane ([0, 0, 1] or z, the default), got " +
           v.shown());
  return a;
}

// A corner of a node-selection box: in 2D a z, if given, is kept (the box
// must then contain z = 0, checked with both corners).
Vec3 SceneReader::box_corner(const Value& v) const {
  if (!planar()) return vector(v);
  const std::size_t n = v.is_list() ? v.items().size() : 0;
  if (n != 2 && n != 3) v.fail("expected [x, y] or [x, y, z], got " + v.shown());
  const std::vector<double> x = v.numbers(n, n);
  return {x[0], x[1], n == 3 ? x[2] : 0.0};
}

const BodyDef& SceneReader::body_named(const Value& v) const {
  const std::string name = v.text();
  std::vector<std::string> names;
  for (const BodyDef& b : s_.bodies) {
    if (b.name == name) return b;
    names.push_back(b.name);
  }
  v.fail("unknown body '" + name + "' (defined: " + yaml::join(names) + ")");
}

// ------------------------------------------------------- time step, bulk q

void SceneReader::read_time_step(const Map& root) {
  TimeStepDef& t = s_.time_step;
  t.where = root.where_of("time_step");
  const auto v = root.find("time_step");
  if (!v) return;
  const Map m(*v, {"cfl", "fixed", "allow_unstable"});
  if (auto a = m.find("allow_unstable")) t.allow_unstable = a->boolean();
  const auto cfl = m.find("cfl");
  const auto fixed = m.find("fixed");
  if (cfl && fixed) fixed->fail("give either cfl or fixed, not both");
  if (cfl) {
    t.cfl = cfl->positive();
    if (t.cfl > 1 && !t.allow_unstable)
      cfl->fail("must be <= 1, got " + cfl->scalar() +
                " (above the stable step; set time_step.allow_unstable: true to run it anyway)");
  }
  if (fixed) {
    t.fixed = fixed->positive();
    t.fixed_where = fixed->where();
  }
}

void SceneReader::read_bulk_viscosity(const Map& root) {
  BulkViscosityDef& q = s_.bulk_viscosity;
  q.where = root.where_of("bulk_viscosity");
  const auto v = root.find("bulk_viscosity");
  if (!v) return;
  const Map m(*v, {"linear", "quadratic"});
  if (auto x = m.find("linear")) q.linear = x->non_negative();
  if (auto x = m.find("quadratic")) q.quadratic = x->non_negative();
}

// --------------------------------------------------------------- materials

// The keys of each model; a key of another model is named as such.
struct ModelKeys {
  std::string_view model;
  Names keys;
};
const std::vector<ModelKeys> kModelKeys{
    {"elastic", {"model", "density", "young", "poisson"}},
    {"linear_elastic", {"model", "density", "young", "poisson"}},
    {"neo_hookean", {"model", "density", "young", "poisson"}},
    {"mooney_rivlin", {"model", "density", "c10", "c01", "bulk"}},
    {"ogden", {"model", "density", "mu", "alpha", "bulk"}},
    {"j2_plasticity", {"model", "density", "young", "poisson", "yield", "hardening", "eos"}},
    {"rigid", {"model", "density"}},
    {"johnson_cook",
     {"model", "density", "young", "poisson", "A", "B", "n", "C", "m", "reference_strain_rate",
      "melt_temperature", "room_temperature", "specific_heat", "taylor_quinney", "eos"}},
};

// eos: {model: mie_gruneisen, c0, s, gamma0} (README.md, contract
// additions), all required; the ranges of materials/eos.cpp.
EosDef read_eos(const Value& v) {
  const Map m(v, {"model", "c0", "s", "gamma0"}, "for eos");
  EosDef e;
  e.where = v.where();
  e.model = m.get("model").choice("eos model", {"mie_gruneisen"});
  e.c0 = m.get("c0").positive();
  e.s = m.get("s").non_negative();
  e.gamma0 = m.get("gamma0").non_negative();
  return e;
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
  mat.density = m.get("density").positive();
  mat.young = m.get("young").positive();
  const Value nu = m.get("poisson");
  mat.poisson = nu.number();
  // nu = 0.5 is incompressible: no finite wave speed for an explicit step.
  if (!(mat.poisson > -1 && mat.poisson < 0.5)) nu.fail("must be in (-1, 0.5), got " + nu.scalar());
}

// The ranges are those of the constructors in materials/ (plasticity.hpp,
// rubber.hpp, material.hpp), so that a bad value is refused here with its
// line rather than later by the engine.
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
      mat.density = m.get("density").positive();
    } else if (mat.model == "elastic" || mat.model == "linear_elastic" ||
               mat.model == "neo_hookean") {
      // neo_hookean: mu, lambda of E and nu.
      read_elastic_constants(mat, m);
    } else if (mat.model == "j2_plasticity") {
      read_elastic_constants(mat, m);
      mat.yield = m.get("yield").positive();
      if (auto x = m.find("hardening")) mat.hardening = x->non_negative();
    } else if (mat.model == "johnson_cook") {
      read_elastic_constants(mat, m);
      mat.A = m.get("A").positive();
      mat.B = m.get("B").non_negative();
      mat.n = m.get("n").positive();
      mat.C = m.get("C").non_negative();
      mat.m = m.get("m").positive();
      if (auto x = m.find("reference_strain_rate")) mat.reference_strain_rate = x->positive();
      if (auto x = m.find("room_temperature")) mat.room_temperature = x->non_negative();
      const Value melt = m.get("melt_temperature");
      mat.melt_temperature = melt.number();
      if (!(mat.melt_temperature > mat.room_temperature))
        melt.fail("must be above room_temperature (" + number_text(mat.room_temperature) +
                  (m.has("room_temperature") ? "" : ", the default") + "), got " + melt.scalar());
      mat.specific_heat = m.get("specific_heat").positive();
      if (auto x = m.find("taylor_quinney")) {
        mat.taylor_quinney = x->number();
        if (!(mat.taylor_quinney >= 0 && mat.taylor_quinney <= 1))
          x->fail("must be in [0, 1], got " + x->scalar());
      }
    } else if (mat.model == "mooney_rivlin") {
      mat.density = m.get("density").positive();
      mat.c10 = m.get("c10").non_negative();
      const Value c01 = m.get("c01");
      mat.c01 = c01.non_negative();
      if (!(mat.c10 + mat.c01 > 0))
        c01.fail("c10 + c01 must be > 0 (the shear modulus is 2 (c10 + c01)), got c10 = " +
                 number_text(mat.c10) + " and c01 = " + c01.scalar());
      mat.bulk = m.get("bulk").positive();
    } else {  // ogden
      mat.density = m.get("density").positive();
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
        if (!(mat.mu[k] * mat.alpha[k] > 0))
          mu.items()[k].fail(
              "mu * alpha must be > 0 for each term (Ogden's stability condition; leave out a "
              "term with mu = 0), got mu = " +
              mu.items()[k].scalar() + " and alpha = " + alpha.items()[k].scalar());
      }
      mat.bulk = m.get("bulk").positive();
    }
    if (auto x = m.find("eos")) mat.eos = read_eos(*x);
    s_.materials.push_back(mat);
  }
}

// ------------------------------------------------------------------ bodies

BodyDef SceneReader::read_body(const Value& v) {
  const Map raw = Map::any(v);
  BodyDef b;
  b.where = v.where();
  const Value name = raw.get("name");
  b.name = name.text();
  if (!is_plain_name(b.name))
    name.fail("body name '" + b.name +
              "' may only use letters, digits, '_' and '-' (it names history columns and files)");
  for (std::size_t i = 0; i < s_.bodies.size(); ++i)
    if (s_.bodies[i].name == b.name)
      name.fail("duplicate body name '" + b.name + "' (already bodies." + std::to_string(i) + ")");
  b.type = raw.get("type").choice("body type", {"deformable", "rigid", "surface"});
  if (b.type == "deformable") {
    read_deformable(b, v);
  } else if (b.type == "rigid") {
    read_rigid(b, v);
  } else {
    read_surface(b, v);
  }
  return b;
}

void SceneReader::read_deformable(BodyDef& b, const Value& v) {
  const Map m(v,
              {"name", "type", "material", "mesh", "element", "hourglass", "translate",
               "initial_velocity", "initial_angular_velocity"},
              "for type: deformable");
  const Value material = m.get("material");
  read_body_material(b, material);
  for (const MaterialDef& mat : s_.materials)
    if (mat.name == b.material && mat.model == "rigid")
      material.fail("material '" + b.material + "' is rigid: it is for bodies of type: rigid");

  b.element = planar() ? "quad4" : "hex8";
  const auto element_key = m.find("element");
  if (element_key) {
    const Value& e = *element_key;
    b.element = e.choice("element", kElements, kElementsLater);
    const bool solid_element = b.element == "hex8" || b.element == "hex8_full" || b.element == "tet4";
    if (solid_element && planar())
      e.fail(b.element + " needs a 3d scene (this one is " + dimension_name() + "; use quad4 or tri3)");
    if (!solid_element && !planar())
      e.fail(b.element + " is a 2D element (this scene is 3d; use hex8, hex8_full or tet4)");
  }
  const Value mesh = m.get("mesh");
  read_mesh(b, mesh);
  // What each generator makes (SCENE.md): box and sphere hex8 | tet4,
  // rectangle quad4 | tri3, cylinder hex8, disc quad4 (hex8_full runs any
  // hex8 mesh).
  if (element_key && !b.mesh.generate.empty()) {
    const std::string& g = b.mesh.generate;
    const std::string& el = b.element;
    const bool hex = el == "hex8" || el == "hex8_full";
    bool ok = true;
    if (g == "box") ok = hex || el == "tet4";
    if (g == "rectangle") ok = el == "quad4" || el == "tri3";
    if (g == "cylinder") ok = hex;
    if (g == "sphere") ok = hex || el == "tet4";
    if (g == "disc") ok = el == "quad4";
    if (!ok)
      element_key->fail("generator '" + g + "' makes " +
                        (g == "box" || g == "sphere" ? std::string("hex8 (or hex8_full) or tet4")
                         : g == "rectangle" ? std::string("quad4 or tri3")
                         : g == "disc"      ? std::string("quad4")
                                            : std::string("hex8 (or hex8_full)")) +
                        " elements, not " + el +
                        (el == "tet4" && g != "box" ? "; import a tet4 mesh with mesh.file" : "") +
                        (el == "tri3" && g == "disc" ? "; import a tri3 mesh with mesh.file" : ""));
  }
  read_hourglass(b, m);
  if (auto x = m.find("translate")) b.translate = vector(*x);
  if (auto x = m.find("initial_velocity")) {
    b.initial_velocity = vector(*x);
    // A uniform radial velocity would move a ring sideways, which is not axisymmetric.
    if (s_.dimension == Dimension::axisymmetric && b.initial_velocity.x() != 0)
      x->fail("in an axisymmetric scene a body moves along the axis only: [0, vy]");
  }
  if (auto x = m.find("initial_angular_velocity")) read_angular_velocity(b, *x);
  // An imported mesh's nodes are known only when build_model() reads it.
  if (s_.dimension == Dimension::axisymmetric && b.mesh.file.empty())
    check_axisymmetric_placement(b, mesh);
}

void SceneReader::read_body_material(BodyDef& b, const Value& material) {
  b.material = material.text();
  std::vector<std::string> names;
  for (const MaterialDef& mat : s_.materials) names.push_back(mat.name);
  if (std::find(names.begin(), names.end(), b.material) == names.end())
    material.fail("unknown material '" + b.material + "' (" +
                  (names.empty() ? "no materials defined" : "defined: " + yaml::join(names)) + ")");
}

// A rigid body: a mesh that only gives its shape (the contact surface) and,
// with the material's density, its mass, centre and inertia; six degrees of
// freedom. Any material will do (only its density is read). Or a ball,
// `shape: {sphere: {center, radius}}` (the one shape of finite volume): an
// exact sphere for contact, mass 4/3 pi R^3 rho and inertia 2/5 M R^2.
void SceneReader::read_rigid(BodyDef& b, const Value& v) {
  const bool ball = Map::any(v).has("shape");
  const Map m = ball ? Map(v,
                           {"name", "type", "material", "shape", "translate", "initial_velocity",
                            "initial_angular_velocity", "motion"},
                           "for type: rigid with a shape")
                     : Map(v,
                           {"name", "type", "material", "mesh", "element", "translate",
                            "initial_velocity", "initial_angular_velocity", "motion"},
                           "for type: rigid");
  if (planar())
    m.get("type").fail("rigid bodies need a 3d scene (not implemented in " + dimension_name() +
                       ")");
  read_body_material(b, m.get("material"));
  if (ball) {
    const Map shapes(m.get("shape"), {"sphere"}, "for a rigid body (the one shape with a volume)");
    if (shapes.entries().size() != 1)
      shapes.fail("give one shape: {sphere: {center: [x, y, z], radius: R}}");
    const Map::Entry& sphere = shapes.entries().front();
    if (const auto inside = Map::any(sphere.value).find("inside"))
      inside->fail("a rigid ball is solid: inside is for a type: surface cavity");
    read_shape(b.shape, sphere);
  } else {
    b.element = "hex8";
    if (auto e = m.find("element")) b.element = e->choice("element for a rigid body", {"hex8"});
    read_mesh(b, m.get("mesh"));
  }
  if (auto x = m.find("translate")) b.translate = vector(*x);
  if (auto x = m.find("initial_velocity")) b.initial_velocity = vector(*x);
  if (auto x = m.find("initial_angular_velocity")) read_angular_velocity(b, *x);
  b.motion.where = m.where_of("motion");
  b.motion.kind = MotionDef::Kind::free;
  const auto motion = m.find("motion");
  if (!motion) return;
  if (motion->is_scalar()) {
    const std::string k = motion->choice("motion", {"free", "fixed"});
    b.motion.kind = k == "free" ? MotionDef::Kind::free : MotionDef::Kind::fixed;
  } else {
    const Map moving(*motion, {"velocity"}, "for a rigid body's motion");
    b.motion.kind = MotionDef::Kind::velocity;
    b.motion.velocity = vector(moving.get("velocity"));
  }
  if (b.motion.kind != MotionDef::Kind::free &&
      (b.initial_velocity.squaredNorm() > 0 || b.initial_angular_velocity.squaredNorm() > 0))
    motion->fail("a fixed or moving rigid body takes no initial_velocity or "
                 "initial_angular_velocity (its motion is given here)");
}

void SceneReader::read_mesh(BodyDef& b, const Value& v) {
  MeshDef& mesh = b.mesh;
  mesh.where = v.where();
  const Map raw = Map::any(v);
  const auto file = raw.find("file");
  const auto generate_key = raw.find("generate");
  if (file && generate_key) file->fail("give either generate or file, not both");
  if (!file && !generate_key)
    raw.fail(
        "give generate: box | cylinder | rectangle | disc, or file: PATH (a .msh, .vtu or .vtk "
        "mesh)");
  if (file) {
    read_mesh_file(mesh, raw, *file);
    return;
  }
  if (auto x = raw.find("blocks"))
    x->fail("blocks is for an imported mesh (file: PATH), not for generate");
  const Value generate = *generate_key;
  mesh.generate =
      generate.choice("generator", {"box", "cylinder", "rectangle", "disc", "sphere"}, {"rod"});
  const bool solid =
      mesh.generate == "box" || mesh.generate == "cylinder" || mesh.generate == "sphere";
  if (solid && planar())
    generate.fail(mesh.generate + " makes a 3d mesh (this scene is " + dimension_name() +
                  "; use rectangle or disc)");
  if (!solid && !planar())
    generate.fail(mesh.generate +
                  " makes a 2D mesh (this scene is 3d; use box, cylinder or sphere)");
  const std::string context = "for generate: " + mesh.generate;

  if (mesh.generate == "box" || mesh.generate == "rectangle") {
    const Map m(v, {"generate", "size", "cells", "origin"}, context);
    const Value size = m.get("size");
    mesh.size = vector(size);
    const std::size_t n = planar() ? 2 : 3;
    for (std::size_t i = 0; i < n; ++i)
      if (!(mesh.size[static_cast<int>(i)] > 0))
        size.items()[i].fail("must be > 0, got " + size.items()[i].scalar());
    const Value cells = m.get("cells");
    if (!cells.is_list() || cells.items().size() != n)
      cells.fail(std::string("expected ") + (n == 3 ? "[nx, ny, nz]" : "[nx, ny]") + ", got " +
                 cells.shown());
    for (std::size_t i = 0; i < n; ++i) mesh.cells[i] = cells.items()[i].integer(1);
    if (n == 2) mesh.cells[2] = 1;
    if (auto o = m.find("origin")) mesh.origin = vector(*o);
    return;
  }

  const bool cylinder = mesh.generate == "cylinder";
  // sphere: radius, cells {radial}, origin (the centre); the disc also takes half.
  const bool sphere = mesh.generate == "sphere";
  const Map m(v,
              cylinder ? Names{"generate", "radius", "length", "axis", "cells", "origin"}
              : sphere ? Names{"generate", "radius", "cells", "origin"}
                       : Names{"generate", "radius", "cells", "origin", "half"},
              context);
  mesh.radius = m.get("radius").positive();
  const Value cells_value = m.get("cells");
  if (!cells_value.is_map())
    cells_value.fail(std::string("expected ") +
                     (cylinder ? "{radial: nr, axial: na}" : "{radial: nr}") + ", got " +
                     cells_value.shown());
  const Map cells(cells_value, cylinder ? Names{"radial", "axial"} : Names{"radial"}, context);
  mesh.radial = cells.get("radial").integer(1);
  if (cylinder) {
    mesh.length = m.get("length").positive();
    mesh.axial = cells.get("axial").integer(1);
    if (auto a = m.find("axis")) mesh.axis = a->choice("axis", {"x", "y", "z"})[0] - 'x';
  } else if (auto h = m.find("half")) {
    mesh.half = h->boolean();
  }
  if (auto o = m.find("origin")) mesh.origin = vector(*o);
}

// mesh.file: resolved against the scene file's folder and checked to exist
// (and to be of a type the engine reads); build_model() reads it.
void SceneReader::read_mesh_file(MeshDef& mesh, const Map& raw, const Value& file) {
  for (const Map::Entry& e : raw.entries())
    if (contains(kGeneratorKeys, e.key))
      e.value.fail("a key of generate, not of file (an imported mesh takes: file, blocks)");
  const Map m(raw.value(), {"file", "blocks"}, "for a mesh file");
  const std::string written = file.text();
  if (written.empty()) file.fail("must not be empty");
  namespace fs = std::filesystem;
  fs::path path(written);
  const bool relative = path.is_relative();
  if (relative) path = fs::path(s_.file).parent_path() / path;
  path = path.lexically_normal();
  mesh.file = path.string();
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".msh" && ext != ".vtu" && ext != ".vtk")
    file.fail("unknown mesh file type '" + ext +
              "'; expected .msh (Gmsh 4.1), .vtu (VTK XML) or .vtk (VTK legacy)");
  std::error_code ec;
  if (!fs::exists(path, ec))
    file.fail("no such file: " + mesh.file +
              (relative ? " (a relative path is from the scene file's folder)" : ""));
  if (fs::is_directory(path, ec)) file.fail(mesh.file + " is a directory, not a mesh file");

  if (auto x = m.find("blocks")) {
    const std::vector<Value> items = x->items();
    if (items.empty()) x->fail("list at least one block (leave blocks out to take them all)");
    for (const Value& item : items) {
      const std::string name = item.text();
      if (name.empty()) item.fail("must not be empty");
      if (std::find(mesh.blocks.begin(), mesh.blocks.end(), name) != mesh.blocks.end())
        item.fail("block '" + name + "' listed twice");
      mesh.blocks.push_back(name);
    }
  }
}

void SceneReader::read_hourglass(BodyDef& b, const Map& body) {
  HourglassDef& h = b.hourglass;
  h.where = body.where_of("hourglass");
  const auto v = body.find("hourglass");
  if (!v) return;
  const Map m(*v, {"model", "coefficient"});
  if (auto x = m.find("model")) {
    const std::string model = x->choice("hourglass model", {"viscous", "stiffness", "none"});
    h.model = model == "viscous"     ? HourglassDef::Model::viscous
              : model == "stiffness" ? HourglassDef::Model::stiffness
                                     : HourglassDef::Model::none;
  }
  if (auto x = m.find("coefficient")) h.coefficient = x->non_negative();
  // Only the one-point hex8 and quad4 have hourglass modes. For the others an
  // hourglass model would be silently ignored: refused, except model: none.
  if (b.element != "hex8" && b.element != "quad4" && h.model != HourglassDef::Model::none) {
    const std::string why = b.element == "hex8_full"
                                ? "hex8_full is fully integrated (2x2x2 points)"
                                : b.element + " is a constant-strain element";
    v->fail(why + " and has no hourglass modes: remove hourglass (or give model: none)");
  }
}

// 3d: [wx, wy, wz]. Plane strain: a rotation in the plane, [0, 0, wz].
// Axisymmetric: none (a swirl about the axis has no degree of freedom here).
void SceneReader::read_angular_velocity(BodyDef& b, const Value& v) {
  if (s_.dimension == Dimension::three_d) {
    b.initial_angular_velocity = vector(v);
    return;
  }
  const std::size_t n = v.is_list() ? v.items().size() : 0;
  if (n != 3 && n != 2) v.fail("expected [0, 0, wz], got " + v.shown());
  const std::vector<double> w = v.numbers(n, n);
  const Vec3 omega(w[0], w[1], n == 3 ? w[2] : 0.0);
  if (s_.dimension == Dimension::axisymmetric && omega.norm() != 0)
    v.fail("not available in an axisymmetric scene (no swirl about the axis)");
  if (omega.x() != 0 || omega.y() != 0)
    v.fail("in a plane_strain scene a body turns about z only: [0, 0, wz]");
  b.initial_angular_velocity = omega;
}

// x is the radius in an axisymmetric scene: a body must lie in x >= 0.
void SceneReader::check_axisymmetric_placement(const BodyDef& b, const Value& mesh) {
  const MeshDef& m = b.mesh;
  const bool full_disc = m.generate == "disc" && !m.half;
  const double x_min = m.origin.x() + b.translate.x() - (full_disc ? m.radius : 0.0);
  const double scale = m.generate == "disc" ? m.radius : m.size.x();
  // Rounding of origin + translate - radius is forgiven, nothing more.
  if (x_min < -1e-12 * scale)
    mesh.fail(
        "in an axisymmetric scene a body lies in x >= 0 (x is the radius); this one "
        "reaches x = " +
        number_text(x_min) + (full_disc ? " (a disc about the axis needs half: true)" : ""));
}

void SceneReader::read_surface(BodyDef& b, const Value& v) {
  const Map m(v, {"name", "type", "shape", "motion"}, "for type: surface");
  const Map shapes(m.get("shape"), {"plane", "sphere", "cylinder", "parabolic_cylinder"});
  if (shapes.entries().size() != 1)
    shapes.fail("give exactly one shape, e.g. {plane: {point: [0, 0, 0], normal: [0, 0, 1]}}");
  read_shape(b.shape, shapes.entries().front());

  b.motion.where = m.where_of("motion");
  const auto motion = m.find("motion");
  if (!motion) return;
  if (motion->is_scalar()) {
    if (motion->scalar() == "free")
      motion->fail("free is for rigid bodies (type: rigid); a surface is fixed or {velocity: [..]}");
    motion->choice("motion", {"fixed"});
    b.motion.kind = MotionDef::Kind::fixed;
    return;
  }
  const Map moving(*motion, {"velocity"}, "for a surface's motion");
  b.motion.kind = MotionDef::Kind::velocity;
  b.motion.velocity = vector(moving.get("velocity"));
}

// One of the four shapes (conventions: analytic_surface.hpp). In 2D scenes
// a shape is its section by the plane: a cylinder (axis z) is a circle, a
// parabolic cylinder (axis z) a parabola. Plane strain has no sphere (its
// section would be a cylinder's). Axisymmetric scenes revolve the section
// about y, and the surface projects correctly only if that section does not
// cross the axis or is symmetric about it: a sphere centred on the axis; a
// cylinder's circle centred on the axis (a sphere) or wholly in x >= radius
// (a torus); a parabola with its vertex on the axis and its normal along y
// (a paraboloid of revolution).
void SceneReader::read_shape(ShapeDef& shape, const Map::Entry& entry) {
  const Value& v = entry.value;
  shape.kind = entry.key;
  shape.where = v.where();
  const bool axisymmetric = s_.dimension == Dimension::axisymmetric;
  // Rounding of a computed value (a --set, a study) is forgiven, nothing more.
  const auto on_axis = [](double x, double scale) { return std::abs(x) <= 1e-12 * scale; };
  // Required in 3d; in 2D it can only be z, the default.
  const auto read_axis = [this](const Map& m) {
    if (!planar()) return axis_direction(m.get("axis"));
    const auto a = m.find("axis");
    return a ? axis_direction(*a) : Vec3(Vec3::UnitZ());
  };

  if (shape.kind == "plane") {
    const Map plane(v, {"point", "normal"}, "for a plane");
    shape.point = vector(plane.get("point"));
    shape.normal = unit_vector(plane.get("normal"));
    return;
  }

  if (shape.kind == "sphere") {
    if (s_.dimension == Dimension::plane_strain)
      v.fail(
          "a sphere is not available in a plane_strain scene (a circle in plane strain is a "
          "cylinder along z: use cylinder: {point: [x, y], radius: R})");
    const Map sphere(v, {"center", "radius", "inside"}, "for a sphere");
    shape.radius = sphere.get("radius").positive();
    const Value center = sphere.get("center");
    shape.center = vector(center);
    if (axisymmetric) {
      if (!on_axis(shape.center.x(), shape.radius))
        center.fail("in an axisymmetric scene a sphere is centred on the axis (x = 0), got x = " +
                    number_text(shape.center.x()));
      shape.center.x() = 0;
    }
    if (auto x = sphere.find("inside")) shape.inside = x->boolean();
    return;
  }

  if (shape.kind == "cylinder") {
    const Map cylinder(v, {"point", "axis", "radius", "inside"}, "for a cylinder");
    shape.radius = cylinder.get("radius").positive();
    const Value point = cylinder.get("point");
    shape.point = vector(point);
    shape.axis = read_axis(cylinder);
    if (axisymmetric) {
      const double x = shape.point.x();
      if (on_axis(x, shape.radius)) {
        shape.point.x() = 0;
      } else if (x < shape.radius) {
        point.fail(
            "in an axisymmetric scene a cylinder (a circle revolved about the axis) is centred "
            "on the axis (x = 0, a sphere) or lies in x >= 0 (x >= radius, a torus), got x = " +
            number_text(x) + " with radius " + number_text(shape.radius));
      }
    }
    if (auto x = cylinder.find("inside")) shape.inside = x->boolean();
    return;
  }

  // parabolic_cylinder
  const Map para(v, {"point", "axis", "normal", "curvature"}, "for a parabolic_cylinder");
  const Value point = para.get("point");
  shape.point = vector(point);
  shape.axis = read_axis(para);
  const Value normal = para.get("normal");
  const Vec3 n = unit_vector(normal);
  // A tolerance for rounding of written or computed directions, not a
  // licence for a tilted normal: the frame is then made exactly orthonormal.
  const double along = n.dot(shape.axis);
  if (std::abs(along) > 1e-9)
    normal.fail("must be perpendicular to axis (normal . axis = " + number_text(along) +
                " after normalising both)");
  shape.normal = (n - along * shape.axis).normalized();
  shape.curvature = para.get("curvature").positive();
  if (axisymmetric) {
    if (!on_axis(shape.point.x(), 1 / shape.curvature))
      point.fail(
          "in an axisymmetric scene a parabolic_cylinder (a parabola revolved about the axis) "
          "has its vertex on the axis (x = 0), got x = " +
          number_text(shape.point.x()));
    if (std::abs(shape.normal.x()) > 1e-9)
      normal.fail(
          "in an axisymmetric scene a parabolic_cylinder's normal is along the axis: [0, 1] or "
          "[0, -1]");
    shape.point.x() = 0;
    shape.normal = Vec3(0, shape.normal.y() > 0 ? 1 : -1, 0);
  }
}

// ---------------------------------------------------------------- contacts

ContactDef SceneReader::read_contact(const Value& v) {
  const Map m(v, {"pair", "method", "friction", "friction_direction", "penalty"});
  ContactDef c;
  c.where = v.where();
  const Value pair = m.get("pair");
  if (!pair.is_list() || pair.items().size() != 2)
    pair.fail("expected a pair [body, body], got " + pair.shown());
  const BodyDef& a = body_named(pair.items()[0]);
  const BodyDef& b = body_named(pair.items()[1]);
  if (a.type == "surface" && b.type == "surface")
    pair.fail("a contact needs a deformable body ('" + a.name + "' and '" + b.name +
              "' are surfaces)");
  for (std::size_t i = 0; i < s_.contacts.size(); ++i)
    if (same_pair(a.name, b.name, s_.contacts[i].a, s_.contacts[i].b))
      pair.fail("duplicate contact pair (also contacts." + std::to_string(i) + ")");
  c.a = a.name;
  c.b = b.name;

  if (auto x = m.find("method"))
    c.method = x->choice("contact method", {"bipotential", "penalty"});
  if (auto x = m.find("friction")) {
    if (x->is_list()) {
      if (x->items().size() != 2) x->fail("expected mu or [mu1, mu2], got " + x->shown());
      if (planar())
        x->fail("orthotropic friction [mu1, mu2] needs a 3d scene (a 2D contact has one tangent)");
      c.mu1 = x->items()[0].non_negative();
      c.mu2 = x->items()[1].non_negative();
      c.orthotropic = true;
    } else {
      c.mu1 = c.mu2 = x->non_negative();
    }
  }
  // Read whatever the method or friction: a study that varies those with
  // --set must not have to delete these keys.
  if (auto x = m.find("friction_direction")) c.friction_direction = unit_vector(*x);
  if (auto x = m.find("penalty")) c.penalty_scale = Map(*x, {"scale"}).get("scale").positive();
  return c;
}

// ----------------------------------------------------- boundary conditions

BoundaryConditionDef SceneReader::read_boundary_condition(const Value& v) {
  const Map m(v, {"nodes", "fix", "velocity"});
  BoundaryConditionDef bc;
  bc.where = v.where();
  NodeSelectDef& sel = bc.nodes;
  const Value nodes_value = m.get("nodes");
  sel.where = nodes_value.where();
  const Map nodes(nodes_value, {"body", "box", "group"});
  const Value body = nodes.get("body");
  sel.body = body_named(body).name;
  if (body_named(body).type == "rigid")
    body.fail("'" + sel.body +
              "' is rigid: it moves as a whole, give its motion (free, fixed or {velocity: [..]}) "
              "instead of boundary conditions");
  if (body_named(body).type != "deformable")
    body.fail("'" + sel.body +
              "' is a surface; boundary conditions hold nodes of deformable bodies");
  const auto box = nodes.find("box");
  const auto group = nodes.find("group");
  if (box && group) group->fail("give box or group, not both");
  if (!box && !group) nodes.fail("give box: [[min], [max]] or group: NAME");
  if (box) {
    if (!box->is_list() || box->items().size() != 2)
      box->fail("expected [[min], [max]], got " + box->shown());
    sel.has_box = true;
    sel.box_min = box_corner(box->items()[0]);
    sel.box_max = box_corner(box->items()[1]);
    for (int i = 0; i < 3; ++i)
      if (sel.box_min[i] > sel.box_max[i])
        box->fail(std::string("min exceeds max in ") + char('x' + i) + " (" +
                  number_text(sel.box_min[i]) + " > " + number_text(sel.box_max[i]) + ")");
    if (planar() && !(sel.box_min.z() <= 0 && sel.box_max.z() >= 0))
      box->fail("in a 2D scene the box must contain z = 0, the plane of the nodes");
  }
  if (group) {
    sel.group = group->text();
    if (sel.group.empty()) group->fail("must not be empty");
  }

  const auto fix = m.find("fix");
  const auto velocity = m.find("velocity");
  if (fix && velocity) velocity->fail("give fix or velocity, not both");
  if (!fix && !velocity) m.fail("give fix: [x, y, z] (a subset) or velocity: [vx, vy, vz]");
  if (fix) {
    if (!fix->is_list() || fix->items().empty())
      fix->fail("expected the components to fix, e.g. [x, y], got " + fix->shown());
    for (const Value& c : fix->items()) {
      const int i = c.choice("component", {"x", "y", "z"})[0] - 'x';
      if (i == 2 && planar())
        c.fail("z is not a degree of freedom in a " + dimension_name() + " scene");
      if (bc.fix[i]) c.fail("listed twice");
      bc.fix[i] = true;
    }
  }
  if (velocity) {
    bc.has_velocity = true;
    bc.velocity = vector(*velocity);
  }
  return bc;
}

// ------------------------------------------------------------------ output

void SceneReader::read_output(const Map& root) {
  OutputDef& out = s_.output;
  out.where = root.where_of("output");
  // SCENE.md is silent: 200 history rows over the run.
  out.history_interval = s_.end_time / 200;
  const auto v = root.find("output");
  if (!v) return;
  const Map m(*v, {"dir", "frames", "fields", "history_interval", "probes"});
  if (auto x = m.find("dir")) {
    out.dir = x->text();
    if (out.dir.empty()) x->fail("must not be empty");
  }
  if (auto x = m.find("frames")) out.frames = x->integer(0);
  if (auto x = m.find("fields")) {
    out.fields.clear();
    for (const Value& f : x->items()) {
      const std::string name = f.choice("field", kFields);
      if (std::find(out.fields.begin(), out.fields.end(), name) != out.fields.end())
        f.fail("listed twice");
      out.fields.push_back(name);
    }
  }
  if (auto x = m.find("history_interval")) out.history_interval = x->positive();
  if (auto x = m.find("probes")) {
    for (const Value& item : x->items()) {
      const ProbeDef p = read_probe(item);
      for (std::size_t i = 0; i < out.probes.size(); ++i) {
        const ProbeDef& q = out.probes[i];
        if (q.quantity == p.quantity && q.body == p.body &&
            same_pair(q.pair_a, q.pair_b, p.pair_a, p.pair_b))
          item.fail("duplicate probe (also output.probes." + std::to_string(i) + ")");
      }
      out.probes.push_back(p);
    }
  }
}

ProbeDef SceneReader::read_probe(const Value& v) {
  const Map m(v, {"body", "pair", "quantity"});
  ProbeDef p;
  p.where = v.where();
  const auto body = m.find("body");
  const auto pair = m.find("pair");
  if (body && pair) pair->fail("give body or pair, not both");
  if (!body && !pair) m.fail("give body: NAME or pair: [a, b]");
  const Value quantity = m.get("quantity");
  if (body) {
    const BodyDef& b = body_named(*body);
    if (b.type == "surface")
      body->fail("'" + b.name + "' is a surface; probes read deformable and rigid bodies");
    p.body = b.name;
    if (contains(kPairQuantities, quantity.scalar()))
      quantity.fail(quantity.scalar() +
                    " is a contact quantity: give pair: [a, b] instead of body");
    p.quantity = quantity.choice("body quantity", kBodyQuantities);
    return p;
  }
  if (!pair->is_list() || pair->items().size() != 2)
    pair->fail("expected a pair [body, body], got " + pair->shown());
  p.pair_a = body_named(pair->items()[0]).name;
  p.pair_b = body_named(pair->items()[1]).name;
  std::vector<std::string> pairs;
  bool found = false;
  for (const ContactDef& c : s_.contacts) {
    found = found || same_pair(c.a, c.b, p.pair_a, p.pair_b);
    pairs.push_back("[" + c.a + ", " + c.b + "]");
  }
  if (!found)
    pair->fail("[" + p.pair_a + ", " + p.pair_b + "] is not a contact pair (" +
               (pairs.empty() ? "no contacts defined" : "contacts: " + yaml::join(pairs)) + ")");
  if (contains(kBodyQuantities, quantity.scalar()))
    quantity.fail(quantity.scalar() + " is a body quantity: give body: NAME instead of pair");
  p.quantity = quantity.choice("contact quantity", kPairQuantities);
  return p;
}

// --------------------------------------------------------------- the file

std::string read_file(const std::string& path) {
  std::error_code ec;
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path, ec))
    throw SceneError(path + ": cannot open scene file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw SceneError(path + ": cannot read scene file");
  return text.str();
}

}  // namespace

SceneDef load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  const std::string text = read_file(path);
  YAML::Node root;
  try {
    const std::vector<YAML::Node> documents = YAML::LoadAll(text);
    if (documents.size() > 1)
      throw SceneError(SourceRef{path, documents[1].Mark().line + 1, ""},
                       "a scene file holds one YAML document; a second one starts here");
    if (!documents.empty()) root = documents.front();
  } catch (const YAML::Exception& e) {
    throw SceneError(SourceRef{path, e.mark.line + 1, ""}, "YAML syntax error: " + e.msg);
  }
  if (root.IsNull()) throw SceneError(path + ": the scene is empty (it needs end_time and bodies)");
  const int root_line = std::max(root.Mark().line + 1, 1);
  if (!root.IsMap()) {
    const yaml::Source plain(path, {});
    Value(plain, root, "", root_line)
        .fail("expected a map of scene keys (end_time, bodies, ...), got " +
              Value(plain, root, "", root_line).shown());
  }

  const yaml::Source source(path, yaml::apply_overrides(root, overrides));
  SceneDef scene;
  scene.file = path;
  scene.overrides = overrides;
  try {
    SceneReader(scene).read(Value(source, root, "", root_line));
  } catch (const YAML::Exception& e) {
    // Not expected (the reader only walks the tree), but a bad input must
    // still come out as a SceneError (exit status 2), never as a crash.
    throw SceneError(SourceRef{path, e.mark.line + 1, ""}, e.msg);
  }
  return scene;
}

}  // namespace impact
