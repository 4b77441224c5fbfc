// SceneDef -> Model: meshes generated and placed, element batches with their
// reference geometry and lumped masses, constraints, contact pairs. Errors
// that need the meshes to be found (a box with no nodes, a pair that this
// engine cannot solve yet) are SceneErrors that name the scene's line.
#include "setup/build_model.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <new>
#include <numbers>

#include "elements/reference_geometry.hpp"
#include "mesh/mesh_generators.hpp"
#include "mesh/mesh_readers.hpp"
#include "model/boundary.hpp"
#include "model/parallel_fill.hpp"
#include "setup/memory_estimate.hpp"
#include "setup/setup_parts.hpp"

namespace impact {
namespace {

// A motion as written (table or rotation) as the law the step follows;
// `velocity`: a rotation's axis point's velocity (a spiral), if given.
MotionLaw motion_law(const MotionDef& d, const Vec3& velocity) {
  MotionLaw law;
  law.kind = d.kind == MotionDef::Kind::table ? MotionLaw::Kind::table : MotionLaw::Kind::rotation;
  law.table = d.table;
  law.point = d.point;
  law.axis = d.axis;
  law.angular_velocity = d.angular_velocity;
  law.velocity = velocity;
  return law;
}

// The probes of output.probes as indices and enums (the loader has checked
// the names and quantities against the scene).
std::vector<Probe> resolve_probes(
    const Model& m, const std::vector<ProbeDef>& defs,
    const std::vector<std::map<std::string, std::vector<int>>>& groups) {
  using Q = Probe::Quantity;
  static const std::pair<const char*, Q> kQuantities[] = {{"bbox", Q::bbox},
                                                          {"velocity", Q::velocity},
                                                          {"angular_velocity", Q::angular_velocity},
                                                          {"position", Q::position},
                                                          {"energy", Q::energy},
                                                          {"normal_force", Q::normal_force},
                                                          {"tangential_force", Q::tangential_force},
                                                          {"eroded", Q::eroded},
                                                          {"reaction", Q::reaction}};
  std::vector<Probe> out;
  for (const ProbeDef& d : defs) {
    Probe p;
    bool known = false;
    for (const auto& [name, q] : kQuantities)
      if (d.quantity == name) p.quantity = q, known = true;
    if (!known) throw SceneError(d.where, "unknown probe quantity '" + d.quantity + "'");
    if (d.on_nodes) {
      p.body = m.body_index(d.body);
      // Summed in increasing node order, each node once.
      p.nodes = select_nodes(m, d.nodes, groups);
      std::sort(p.nodes.begin(), p.nodes.end());
      p.nodes.erase(std::unique(p.nodes.begin(), p.nodes.end()), p.nodes.end());
      for (int r = 0; r < m.rod_nodes.size(); ++r)
        if (std::binary_search(p.nodes.begin(), p.nodes.end(), m.rod_nodes.node[r]))
          p.rod_nodes.push_back(r);
    } else if (p.on_pair()) {
      for (int k = 0; k < static_cast<int>(m.contacts.size()) && p.pair < 0; ++k) {
        const std::string& a = m.bodies[m.contacts[k].a].name;
        const std::string& b = m.bodies[m.contacts[k].b].name;
        if ((a == d.pair_a && b == d.pair_b) || (a == d.pair_b && b == d.pair_a)) p.pair = k;
      }
      if (p.pair < 0)
        throw SceneError(d.where, "no contact pair [" + d.pair_a + ", " + d.pair_b + "] to probe");
    } else {
      p.body = m.body_index(d.body);
      if (p.body < 0) throw SceneError(d.where, "unknown body '" + d.body + "'");
      if (p.quantity == Q::eroded && !body_erodes(m, m.bodies[p.body]))
        throw SceneError(d.where, "body '" + d.body +
                                      "' cannot erode: its material has no failure or "
                                      "erosion (README \"Failure and erosion\")");
    }
    out.push_back(p);
  }
  return out;
}

// ContactPair::candidates of a body against an analytic surface. A node is
// on the boundary when one of the element faces through it belongs to one
// element only; each node decides from the faces of its own elements (the
// node-to-corner lists), in parallel, without the mesh-wide face sort of
// extract_boundary (whose peak is 250 bytes per element: measured +251 MB of
// peak memory on a 1M-element box when this used it).
std::vector<int> surface_candidates(const Model& m, const Body& body) {
  std::vector<char> on(body.node_count, body.batches.empty() ? 1 : 0);
  auto node_on_boundary = [&](int i, std::vector<broadphase::Facet>& faces) {
    faces.clear();
    for (int k = m.node_corner_start[i]; k < m.node_corner_start[i + 1]; ++k) {
      const std::size_t slot = m.corner_of_node[k];
      for (int bi : body.batches) {
        const ElementBatch& b = m.batches[bi];
        if (slot < b.corner_offset || slot >= b.corner_offset + b.conn.size()) continue;
        const std::size_t e = (slot - b.corner_offset) / b.npe;
        const int corner = static_cast<int>((slot - b.corner_offset) % b.npe);
        for (const broadphase::Facet& f : broadphase::local_faces(boundary_type(b.type))) {
          if (std::find(f.begin(), f.end(), corner) == f.end()) continue;
          broadphase::Facet key{-1, -1, -1, -1};
          for (int q = 0; q < 4 && f[q] >= 0; ++q) key[q] = b.conn[e * b.npe + f[q]];
          std::sort(key.begin(), key.end());
          faces.push_back(key);
        }
      }
    }
    std::sort(faces.begin(), faces.end());
    for (std::size_t a = 0; a < faces.size();) {
      std::size_t z = a + 1;
      while (z < faces.size() && faces[z] == faces[a]) ++z;
      if (z - a == 1) return true;  // a face of one element
      a = z;
    }
    return false;
  };
  if (!body.batches.empty())
    tbb::parallel_for(tbb::blocked_range<int>(0, body.node_count, 1024),
                      [&](const tbb::blocked_range<int>& r) {
                        std::vector<broadphase::Facet> faces;
                        for (int local = r.begin(); local < r.end(); ++local)
                          on[local] = node_on_boundary(body.first_node + local, faces);
                      });
  std::vector<int> nodes;
  for (int i = 0; i < body.node_count; ++i) {
    const auto& c = m.info.constraint[body.first_node + i];
    if (on[i] && !(c[0] && c[1] && c[2])) nodes.push_back(body.first_node + i);
  }
  return nodes;
}

}  // namespace

AnalyticSurface make_surface(const ShapeDef& shape) {
  if (shape.kind == "sphere")
    return AnalyticSurface::sphere(shape.center, shape.radius, shape.inside);
  if (shape.kind == "cylinder")
    return AnalyticSurface::cylinder(shape.point, shape.axis, shape.radius, shape.inside);
  if (shape.kind == "parabolic_cylinder")
    return AnalyticSurface::parabolic_cylinder(shape.point, shape.axis, shape.normal,
                                               shape.curvature);
  if (shape.kind != "plane") throw SceneError(shape.where, "unknown shape '" + shape.kind + "'");
  return AnalyticSurface::plane(shape.point, shape.normal);
}

Model build_model(const SceneDef& def) {
  Model m;
  m.def = def;
  m.dimension = def.dimension;
  m.gravity = def.gravity;
  for (const auto& md : def.materials) {
    m.materials.push_back(make_material(md));
    m.material_names.push_back(md.name);
  }
  const Formulation form = def.dimension == Dimension::three_d        ? Formulation::solid
                           : def.dimension == Dimension::plane_strain ? Formulation::plane_strain
                                                                      : Formulation::axisymmetric;

  // A model larger than memory is refused before its meshes are made (a
  // generated mesh from its cells, a VTK file from the counts it declares),
  // and again with the meshes' own counts before the model's arrays.
  check_model_memory(def);
  // Meshes first: node numbering is body after body.
  std::vector<Mesh> meshes(def.bodies.size());
  std::vector<RodMesh> rod_meshes(def.bodies.size());
  std::vector<std::map<std::string, std::vector<int>>> groups(def.bodies.size());
  int nodes = 0;
  for (std::size_t bi = 0; bi < def.bodies.size(); ++bi) {
    const BodyDef& bd = def.bodies[bi];
    Body body;
    body.name = bd.name;
    body.type = bd.type == "rigid"     ? BodyType::rigid
                : bd.type == "surface" ? BodyType::surface
                                       : BodyType::deformable;
    body.def_index = static_cast<int>(bi);
    if (bd.type == "rigid" && !bd.shape.kind.empty()) {
      // A rigid ball: its centre is its one node (mass and inertia:
      // make_rigid_body), the sphere its contact surface.
      body.first_node = nodes;
      body.node_count = 1;
      nodes += 1;
      body.ball_radius = bd.shape.radius;
      meshes[bi].nodes = {bd.shape.center + bd.translate};
    } else if (bd.type == "deformable" || bd.type == "rigid") {
      if (!bd.mesh.file.empty()) {
        // A file that declares more points or cells than memory holds (a
        // .vtu's NumberOfPoints of 1e12): its allocation fails in the reader.
        const MeshFile file = [&] {
          try {
            return read_mesh_file(bd.mesh.file, bd.mesh.where);
          } catch (const std::bad_alloc&) {
            throw SceneError(bd.mesh.where, bd.mesh.file +
                                                ": not enough memory to read it (it declares more "
                                                "points or cells than this machine can hold)");
          }
        }();
        meshes[bi] = select_mesh(file, element_type(bd), bd.mesh.blocks, bd.mesh.where);
      } else if (bd.element == "rod") {
        rod_meshes[bi] = generate_rod(bd.mesh);  // mesh/generate_rod.cpp
        meshes[bi].nodes = rod_meshes[bi].nodes;
        meshes[bi].node_groups = rod_meshes[bi].node_groups;
      } else {
        meshes[bi] = generate_mesh(bd.mesh, element_type(bd));
      }
      for (auto& p : meshes[bi].nodes) p += bd.translate;
      groups[bi] = meshes[bi].node_groups;
      body.first_node = nodes;
      body.node_count = meshes[bi].node_count();
      nodes += body.node_count;
    } else if (bd.type == "surface") {
      body.surface = make_surface(bd.shape);
      if (bd.motion.kind == MotionDef::Kind::velocity) body.velocity = bd.motion.velocity;
      if (bd.motion.kind == MotionDef::Kind::table || bd.motion.kind == MotionDef::Kind::rotation) {
        m.motions.push_back({motion_law(bd.motion, bd.motion.velocity), {}, static_cast<int>(bi)});
        body.velocity = m.motions.back().law.velocity_at(Vec3::Zero(), 0.0);
      }
    } else {
      throw SceneError(bd.where, "body type '" + bd.type + "' is not implemented");
    }
    m.bodies.push_back(body);
  }

  check_model_memory(def, meshes);
  // The node arrays sized and zeroed in parallel (model/parallel_fill.hpp).
  const auto n_nodes = static_cast<std::size_t>(nodes);
  m.state.resize(nodes);
  parallel_assign(m.info.X, n_nodes, Vec3(Vec3::Zero()));
  m.info.body.assign(n_nodes, 0);
  m.info.constraint.assign(n_nodes, {0, 0, 0});
  parallel_assign(m.info.prescribed, n_nodes, Vec3(Vec3::Zero()));
  for (std::size_t bi = 0; bi < def.bodies.size(); ++bi) {
    Body& body = m.bodies[bi];
    if (body.type == BodyType::surface) continue;
    const BodyDef& bd = def.bodies[bi];
    const Mesh& mesh = meshes[bi];
    tbb::parallel_for(tbb::blocked_range<int>(0, body.node_count, 8192),
                      [&](const tbb::blocked_range<int>& r) {
                        for (int i = r.begin(); i < r.end(); ++i) {
                          m.info.X[body.first_node + i] = mesh.nodes[i];
                          m.info.body[body.first_node + i] = static_cast<int>(bi);
                        }
                      });
    if (body.ball_radius > 0) continue;  // no elements
    int mat = -1;
    for (std::size_t k = 0; k < def.materials.size(); ++k)
      if (def.materials[k].name == bd.material) mat = static_cast<int>(k);
    if (mat < 0) throw SceneError(bd.where, "unknown material '" + bd.material + "'");
    if (bd.element == "rod") continue;  // make_rod, after init_reference
    ElementBatch b;
    b.type = mesh.type;
    b.formulation = form;
    b.body = static_cast<int>(bi);
    b.material = mat;
    b.hourglass = bd.hourglass;
    b.rigid = body.type == BodyType::rigid;
    b.npe = nodes_per_element(mesh.type);
    if (bd.element == "hex8_full") b.points = 8;
    // Constant-strain and fully integrated elements have no hourglass modes
    // (the loader refuses an hourglass model for them).
    if (bd.element != "hex8" && bd.element != "quad4")
      b.hourglass.model = HourglassDef::Model::none;
    b.conn = mesh.connectivity;
    for (int& c : b.conn) c += body.first_node;
    // A material that can fail or erode (README "Failure and erosion"):
    // every element live, every point undamaged.
    const MaterialDef& md = def.materials[mat];
    if (!b.rigid && (md.failure || md.erosion_min_time_step > 0)) {
      if (md.failure) b.failure = make_failure(*md.failure);
      b.erosion_min_time_step = md.erosion_min_time_step;
      b.alive.assign(static_cast<std::size_t>(b.size()), 1);
      if (md.failure) {
        b.damage.assign(static_cast<std::size_t>(b.size()) * b.points, 0.0);
        b.damage_strain.assign(b.damage.size(), 0.0);
      }
    }
    body.batches.push_back(static_cast<int>(m.batches.size()));
    m.batches.push_back(std::move(b));
  }
  init_reference(m);
  for (std::size_t bi = 0; bi < def.bodies.size(); ++bi) {
    if (def.bodies[bi].element != "rod") continue;
    int mat = 0;
    for (std::size_t k = 0; k < def.materials.size(); ++k)
      if (def.materials[k].name == def.bodies[bi].material) mat = static_cast<int>(k);
    make_rod(m, static_cast<int>(bi), rod_meshes[bi], mat);  // setup/rod_setup.cpp
  }
  // A ball's node carries the ball's mass, 4/3 pi R^3 rho (gravity, the
  // history's mass-weighted probes, make_rigid_body); its inertia is its
  // RigidBody's.
  for (std::size_t bi = 0; bi < def.bodies.size(); ++bi) {
    const Body& body = m.bodies[bi];
    if (body.ball_radius <= 0) continue;
    double rho = 0;
    for (std::size_t k = 0; k < def.materials.size(); ++k)
      if (def.materials[k].name == def.bodies[bi].material)
        rho = materials::density(m.materials[k]);
    const double mass = 4.0 / 3.0 * std::numbers::pi * std::pow(body.ball_radius, 3) * rho;
    m.state.mass[body.first_node] = mass;
    m.state.inv_mass[body.first_node] = 1 / mass;
  }

  // Initial velocity: translation plus rotation about the body's centre of mass.
  for (std::size_t bi = 0; bi < def.bodies.size(); ++bi) {
    const Body& body = m.bodies[bi];
    if (body.type == BodyType::surface) continue;
    const BodyDef& bd = def.bodies[bi];
    Vec3 com = Vec3::Zero();
    double mt = 0;
    for (int i = body.first_node; i < body.first_node + body.node_count; ++i) {
      com += m.state.mass[i] * m.info.X[i];
      mt += m.state.mass[i];
    }
    com /= mt;
    for (int i = body.first_node; i < body.first_node + body.node_count; ++i)
      m.state.v[i] = bd.initial_velocity + bd.initial_angular_velocity.cross(m.info.X[i] - com);
    // A rod's sections turn with it.
    if (bd.element == "rod")
      for (int i = body.first_node; i < body.first_node + body.node_count; ++i)
        m.rod_nodes.omega[rod_node_of(m, i)] = bd.initial_angular_velocity;
  }

  // Node -> corner CSR, corners in increasing slot order.
  std::size_t corners = 0;
  for (auto& b : m.batches) {
    b.corner_offset = corners;
    corners += b.conn.size();
  }
  // node_corner_start counts corners in an int and corner_of_node holds them
  // in 32 bits: about 268 million hex8 in one process.
  if (corners > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw SceneError(def.bodies.front().where,
                     "the model has " + std::to_string(corners) +
                         " element corners, more than one process holds (2^31 - 1)");
  m.node_corner_start.assign(nodes + 1, 0);
  for (const auto& b : m.batches)
    for (int c : b.conn) ++m.node_corner_start[c + 1];
  for (int i = 0; i < nodes; ++i) m.node_corner_start[i + 1] += m.node_corner_start[i];
  m.corner_of_node.assign(corners, 0);
  std::vector<int> fill(m.node_corner_start.begin(), m.node_corner_start.end() - 1);
  for (const auto& b : m.batches)
    for (std::size_t k = 0; k < b.conn.size(); ++k)
      m.corner_of_node[fill[b.conn[k]]++] = static_cast<std::uint32_t>(b.corner_offset + k);
  parallel_assign(m.corner_f_int, corners, Vec3(Vec3::Zero()));
  parallel_assign(m.corner_f_hg, corners, Vec3(Vec3::Zero()));

  // Constraints. Axisymmetric: nodes on the axis (x = 0) cannot move radially.
  if (def.dimension == Dimension::axisymmetric)
    for (int i = 0; i < nodes; ++i)
      if (m.info.X[i].x() == 0.0) m.info.constraint[i][0] = 1;
  if (def.dimension != Dimension::three_d)
    for (int i = 0; i < nodes; ++i) m.info.constraint[i][2] = 1;  // 2D: z stays 0
  // A node that a motion holds is held by no other boundary condition
  // (which would win would depend on the order of the list).
  std::vector<int> held_by(nodes, -1);
  for (std::size_t c = 0; c < def.boundary_conditions.size(); ++c) {
    const auto& bc = def.boundary_conditions[c];
    const bool law =
        bc.motion.kind == MotionDef::Kind::table || bc.motion.kind == MotionDef::Kind::rotation;
    const std::vector<int> selected = select_nodes(m, bc.nodes, groups);
    for (int i : selected) {
      const int other = held_by[i];
      if (other >= 0 &&
          (law || def.boundary_conditions[other].motion.kind != MotionDef::Kind::fixed))
        throw SceneError(law ? bc.motion.where : def.boundary_conditions[other].motion.where,
                         "node " + std::to_string(i - m.bodies[m.info.body[i]].first_node) +
                             " of body '" + m.bodies[m.info.body[i]].name +
                             "' is held by boundary_conditions." + std::to_string(other) + " and " +
                             std::to_string(c) +
                             ": a node with a motion takes no other boundary condition");
      held_by[i] = static_cast<int>(c);
    }
    // A rod's rotations (the loader allows these on rods only, beside a
    // motion of its translations too).
    auto hold_rotations = [&](int i) {
      if (!(bc.has_angular_velocity || bc.fix_rotation[0] || bc.fix_rotation[1] ||
            bc.fix_rotation[2]))
        return;
      const int r = rod_node_of(m, i);
      for (int k = 0; k < 3; ++k) {
        if (bc.has_angular_velocity) {
          m.rod_nodes.constraint[r][k] = 2;
          m.rod_nodes.prescribed[r][k] = bc.angular_velocity[k];
        } else if (bc.fix_rotation[k]) {
          m.rod_nodes.constraint[r][k] = 1;
        }
      }
    };
    if (law) {
      m.motions.push_back({motion_law(bc.motion, bc.velocity), selected, -1});
      for (int i : selected) {
        for (int k = 0; k < 3; ++k) {
          if (def.dimension != Dimension::three_d && k == 2) continue;
          m.info.constraint[i][k] = 2;
          m.info.prescribed[i][k] = m.motions.back().law.velocity_at(m.info.X[i], 0.0)[k];
        }
        hold_rotations(i);
      }
      continue;
    }
    for (int i : selected) {
      for (int k = 0; k < 3; ++k) {
        if (bc.has_velocity) {
          if (def.dimension != Dimension::three_d && k == 2) continue;
          m.info.constraint[i][k] = 2;
          m.info.prescribed[i][k] = bc.velocity[k];
        } else if (bc.fix[k]) {
          m.info.constraint[i][k] = 1;
        }
      }
      hold_rotations(i);
    }
  }
  // Rigid bodies: fixed or moving ones are their nodes' constraints (every
  // component); free ones get their six degrees of freedom.
  m.rigid_of_node.assign(nodes, -1);
  for (std::size_t bi = 0; bi < def.bodies.size(); ++bi) {
    const Body& body = m.bodies[bi];
    if (body.type != BodyType::rigid) continue;
    const MotionDef& motion = def.bodies[bi].motion;
    if (motion.kind == MotionDef::Kind::free) {
      m.rigid.push_back(make_rigid_body(m, static_cast<int>(bi)));
      const RigidBody& rb = m.rigid.back();
      for (int i = body.first_node; i < body.first_node + body.node_count; ++i) {
        m.rigid_of_node[i] = static_cast<int>(m.rigid.size()) - 1;
        m.state.v[i] = rb.velocity + rb.omega.cross(rb.r0[i - body.first_node]);
      }
      continue;
    }
    for (int i = body.first_node; i < body.first_node + body.node_count; ++i)
      for (int k = 0; k < 3; ++k) {
        m.info.constraint[i][k] = motion.kind == MotionDef::Kind::fixed ? 1 : 2;
        m.info.prescribed[i][k] = motion.kind == MotionDef::Kind::fixed ? 0.0 : motion.velocity[k];
      }
  }
  for (int i = 0; i < nodes; ++i)
    for (int k = 0; k < 3; ++k) {
      if (m.info.constraint[i][k] == 1) m.state.v[i][k] = 0;
      if (m.info.constraint[i][k] == 2) m.state.v[i][k] = m.info.prescribed[i][k];
    }
  finish_rod_rotations(m);

  // Output fields that need a model which computes them.
  for (const std::string& f : def.output.fields) {
    const bool plastic = f == "plastic_strain", heat = f == "temperature";
    if (!plastic && !heat) continue;
    bool any = false;
    for (const auto& mat : m.materials)
      any = any || (plastic ? materials::has_plastic_strain(mat) : materials::has_temperature(mat));
    if (!any) {
      SourceRef w{def.file, 0, "output.fields"};
      throw SceneError(w, "'" + f + "': no material of this scene computes it (" +
                              (plastic ? "j2_plasticity or johnson_cook" : "johnson_cook") + ")");
    }
  }

  // Contact pairs: a deformable body against an analytic surface.
  for (const auto& cd : def.contacts) {
    const int a = m.body_index(cd.a), b = m.body_index(cd.b);
    if (a < 0 || b < 0) throw SceneError(cd.where, "unknown body '" + (a < 0 ? cd.a : cd.b) + "'");
    // A rigid body has a mesh: it meets other bodies through its facets and
    // surfaces through its nodes, as a deformable one does.
    const bool a_def = m.bodies[a].type != BodyType::surface,
               b_def = m.bodies[b].type != BodyType::surface;
    const bool rigid = m.bodies[a].type == BodyType::rigid || m.bodies[b].type == BodyType::rigid;
    if (rigid && cd.method == "penalty")
      throw SceneError(cd.where,
                       "penalty contact with a rigid body is not implemented (use bipotential)");
    if (rigid && cd.orthotropic && cd.mu1 != cd.mu2)
      throw SceneError(cd.where, "orthotropic friction with a rigid body is not implemented");
    ContactPair p;
    const bool a_ball = m.bodies[a].ball_radius > 0, b_ball = m.bodies[b].ball_radius > 0;
    const RodBatch* rod_a = m.rod_of(a);
    const RodBatch* rod_b = m.rod_of(b);
    if (rod_a && rod_b) {
      // Rod against rod, or a rod with itself: centreline segments
      // (contact/rod_contact.cpp).
      p.kind = ContactPair::Kind::rods;
      p.a = a;
      p.b = b;
      p.rod_radius = rod_a->radius;
      p.rod_radius_b = rod_b->radius;
    } else if (a_def && b_def && (a_ball || b_ball)) {
      // A ball meets a deformable body's nodes; rigid against rigid (a
      // mesh or another ball) has no contact search yet.
      const int ball = a_ball ? a : b, other = a_ball ? b : a;
      if (a == b) throw SceneError(cd.where, "a rigid ball has no self-contact");
      if (m.bodies[other].type == BodyType::rigid)
        throw SceneError(cd.where,
                         "contact between two rigid bodies ('" + cd.a + "' and '" + cd.b +
                             "') is not implemented (one of them can be a type: surface)");
      p.kind = ContactPair::Kind::ball;
      p.a = other;
      p.b = ball;
      if (const RodBatch* rod = rod_a ? rod_a : rod_b) {
        // A rod meets the ball with its centreline segments, at R + r
        // (detect_contacts.cpp): no facets, every segment a candidate.
        p.rod_radius = rod->radius;
        std::vector<char> ends(m.state.size(), 0);
        std::vector<int> starting(m.state.size(), -1);
        for (int e = 0; e < rod->size(); ++e) {
          ends[rod->conn[2 * e + 1]] = 1;
          starting[rod->conn[2 * e]] = e;
        }
        for (int e = 0; e < rod->size(); ++e) {
          p.rod_segments.push_back({rod->conn[2 * e], rod->conn[2 * e + 1]});
          p.rod_segment_follows.push_back(ends[rod->conn[2 * e]]);
          p.rod_segment_next.push_back(starting[rod->conn[2 * e + 1]]);
        }
      } else {
        // The facets the ball's centre meets (detect_contacts.cpp): those
        // wider than the ball (corner 0 to the farthest corner, reference
        // mesh); under smaller ones the body's nodes hold it.
        p.ball_facets = ball_facets(m, m.bodies[other], m.bodies[ball].ball_radius);
        // An eroding body meets the ball with its live boundary's nodes
        // only (free nodes leave contact); others with all their nodes.
        if (body_erodes(m, m.bodies[other]))
          p.candidates = boundary_nodes(m, m.bodies[other], false);
      }
    } else if (a_def && b_def) {
      p.kind = ContactPair::Kind::bodies;
      p.a = a;
      p.b = b;
      if (const RodBatch* rod = rod_a ? rod_a : rod_b) {
        // A rod against a solid (deformable or a rigid mesh): the rod's
        // nodes, spheres of its radius, are the slaves on the solid's
        // boundary facets (contact/body_contact.cpp), one pass.
        p.a = rod->body;
        p.b = rod->body == a ? b : a;
        p.rod_radius = rod->radius;
      }
    } else if (a_def || b_def) {
      p.kind = ContactPair::Kind::surface;
      p.a = a_def ? a : b;
      p.b = a_def ? b : a;
      p.candidates = surface_candidates(m, m.bodies[p.a]);
      if (const RodBatch* rod = m.rod_of(p.a)) p.rod_radius = rod->radius;
    } else {
      throw SceneError(cd.where, "contact between '" + cd.a + "' and '" + cd.b +
                                     "': two analytic surfaces cannot touch anything");
    }
    if (cd.method == "penalty") {
      // Penalty springs take their areas from the reference boundary, which
      // erosion changes (README "Failure and erosion").
      for (int k : {a, b})
        if (body_erodes(m, m.bodies[k]))
          throw SceneError(cd.where, "penalty contact with '" + m.bodies[k].name +
                                         "', whose material can fail or erode, is not "
                                         "implemented (use bipotential)");
      if (p.kind == ContactPair::Kind::bodies && p.a == p.b)
        throw SceneError(cd.where, "penalty self-contact is not implemented (use bipotential)");
      p.penalty = true;
      p.penalty_scale = cd.penalty_scale;
      p.springs_a = penalty_springs(m, p.a, cd.penalty_scale);
      if (p.kind == ContactPair::Kind::bodies)
        p.springs_b = penalty_springs(m, p.b, cd.penalty_scale);
    }
    p.mu = cd.mu1;
    p.orthotropic = cd.orthotropic && cd.mu1 != cd.mu2;
    p.mu2 = cd.mu2;
    p.friction_direction = cd.friction_direction;
    p.name = cd.a + "~" + cd.b;
    m.contacts.push_back(p);
  }
  m.probes = resolve_probes(m, def.output.probes, groups);
  check_initial_penetration(m, def);
  return m;
}

}  // namespace impact
