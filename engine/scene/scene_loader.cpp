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
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "scene/scene_reader.hpp"

namespace impact {
namespace scene_reader {
namespace {

const Names kRootKeys{"title",     "dimension", "thickness",           "end_time",
                      "time_step", "gravity",   "bulk_viscosity",      "materials",
                      "bodies",    "contacts",  "boundary_conditions", "output"};

}  // namespace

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
    s_.thickness = v->in(ranges::kLength);
  }
  s_.end_time = root.get("end_time").positive();
  read_time_step(root);
  read_bulk_viscosity(root);
  if (auto v = root.find("gravity")) {
    s_.gravity = bounded_vector(*v, ranges::kGravity);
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

Vec3 SceneReader::position(const Value& v) const {
  const Vec3 x = vector(v);
  for (int i = 0; i < (planar() ? 2 : 3); ++i)
    if (!ranges::kCoordinate.contains(x[i]))
      v.items()[static_cast<std::size_t>(i)].fail("must be in " + ranges::kCoordinate.text() +
                                                  ", got " +
                                                  v.items()[static_cast<std::size_t>(i)].scalar());
  return x;
}

Vec3 SceneReader::bounded_vector(const Value& v, const ranges::Range& range) const {
  const Vec3 x = vector(v);
  // The norm of finite components can still overflow (1e300 each): inf fails too.
  if (!(x.stableNorm() <= range.hi))
    v.fail("magnitude must be in " + range.text() + ", got " + number_text(x.stableNorm()));
  return x;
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
  const Map m(*v, {"cfl", "fixed", "allow_unstable", "max_steps"});
  if (auto x = m.find("max_steps")) {
    t.max_steps = x->positive();
    if (t.max_steps != std::floor(t.max_steps) || t.max_steps < 1)
      x->fail("expected a whole number of steps >= 1, got " + x->scalar());
  }
  if (auto a = m.find("allow_unstable")) t.allow_unstable = a->boolean();
  const auto cfl = m.find("cfl");
  const auto fixed = m.find("fixed");
  if (cfl && fixed) fixed->fail("give either cfl or fixed, not both");
  if (cfl) {
    t.cfl = cfl->positive();
    t.cfl_where = cfl->where();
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
  if (auto x = m.find("linear")) q.linear = x->in(ranges::kBulkLinear);
  if (auto x = m.find("quadratic")) q.quadratic = x->in(ranges::kBulkQuadratic);
}

}  // namespace scene_reader

namespace {

// The most bytes read from a scene file: the demos' largest scene is 3 KB
// and a scene with long point lists a few hundred; 16 MiB is far past any
// scene (meshes go in mesh files), and `impact check /dev/zero` ends at once.
constexpr std::streamsize kMaxSceneBytes = 16 << 20;

std::string read_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (fs::is_directory(st)) throw SceneError(path + ": cannot open scene file");
  // A device (/dev/zero, a terminal) or a socket is not a scene; a pipe is
  // read (`impact check <(...)`), up to the cap below.
  if (fs::exists(st) && !fs::is_regular_file(st) && !fs::is_fifo(st))
    throw SceneError(path + ": not a regular file (" +
                     (fs::is_character_file(st) ? std::string("a character device")
                      : fs::is_block_file(st)   ? std::string("a block device")
                                                : std::string("a socket or special file")) +
                     "); a scene is a YAML file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path + ": cannot open scene file");
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk), in.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (static_cast<std::streamsize>(text.size()) > kMaxSceneBytes)
      throw SceneError(path + ": larger than " + std::to_string(kMaxSceneBytes >> 20) +
                       " MiB, not a scene file (a scene is a few KB of YAML; meshes go in mesh "
                       "files: mesh.file)");
  }
  if (in.bad()) throw SceneError(path + ": cannot read scene file");
  return text;
}

}  // namespace

SceneDef load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  const std::string text = read_file(path);
  YAML::Node root;
  try {
    root = YAML::Load(text);
    yaml::check_one_document(path, text, "scene");
  } catch (const YAML::Exception& e) {
    throw SceneError(SourceRef{path, e.mark.line + 1, ""}, "YAML syntax error: " + e.msg);
  }
  if (root.IsNull()) throw SceneError(path + ": the scene is empty (it needs end_time and bodies)");
  const int root_line = std::max(root.Mark().line + 1, 1);
  if (!root.IsMap()) {
    const yaml::Source plain(path, {});
    scene_reader::Value(plain, root, "", root_line)
        .fail("expected a map of scene keys (end_time, bodies, ...), got " +
              scene_reader::Value(plain, root, "", root_line).shown());
  }

  const yaml::Source source(path, yaml::apply_overrides(root, overrides));
  SceneDef scene;
  scene.file = path;
  scene.overrides = overrides;
  try {
    scene_reader::SceneReader(scene).read(scene_reader::Value(source, root, "", root_line));
  } catch (const YAML::Exception& e) {
    // Not expected (the reader only walks the tree), but a bad input must
    // still come out as a SceneError (exit status 2), never as a crash.
    throw SceneError(SourceRef{path, e.mark.line + 1, ""}, e.msg);
  }
  return scene;
}

}  // namespace impact
