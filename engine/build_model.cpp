// SceneDef -> Model: meshes generated and placed, element batches with their
// reference geometry and lumped masses, constraints, contact pairs. Errors
// that need the meshes to be found (a box with no nodes, a pair that this
// engine cannot solve yet) are SceneErrors that name the scene's line.
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "body_contact.hpp"
#include "boundary_extraction.hpp"
#include "element_kernel.hpp"
#include "hex8.hpp"
#include "mesh_generators.hpp"
#include "mesh_readers.hpp"
#include "model.hpp"
#include "quad4.hpp"
#include "simplex.hpp"

namespace impact {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

materials::Material make_material(const MaterialDef& d) {
  try {
    // A rigid material has a density only; its slot in Model::materials keeps
    // the indices aligned and is never evaluated (rigid batches compute no
    // stress: compute_internal_forces skips them).
    if (d.model == "rigid") return materials::Elastic({d.density, 1.0, 0.0});
    if (d.model == "elastic") return materials::Elastic({d.density, d.young, d.poisson});
    if (d.model == "linear_elastic")
      return materials::LinearElastic({d.density, d.young, d.poisson});
    if (d.model == "neo_hookean") return materials::NeoHookean({d.density, d.young, d.poisson});
    if (d.model == "mooney_rivlin")
      return materials::MooneyRivlin({d.density, d.c10, d.c01, d.bulk});
    if (d.model == "ogden") return materials::Ogden({d.density, d.mu, d.alpha, d.bulk});
    std::optional<materials::MieGruneisenParams> eos;
    if (d.eos) eos = materials::MieGruneisenParams{d.density, d.eos->c0, d.eos->s, d.eos->gamma0};
    if (d.model == "j2_plasticity")
      return materials::J2Plasticity({d.density, d.young, d.poisson, d.yield, d.hardening, eos});
    if (d.model == "johnson_cook")
      return materials::JohnsonCook({d.density, d.young, d.poisson, d.A, d.B, d.n, d.C, d.m,
                                     d.reference_strain_rate, d.melt_temperature,
                                     d.room_temperature, d.specific_heat, d.taylor_quinney, eos});
    // The loader takes `eos` on the two models above only.
    if (d.eos) throw SceneError(d.eos->where, "model '" + d.model + "' cannot take an eos");
  } catch (const std::invalid_argument& e) {
    throw SceneError(d.where, e.what());
  }
  throw SceneError(d.where, "material model '" + d.model + "' is not implemented");
}

// The mesh topology of a scene's element name (hex8_full runs a hex8 mesh).
ElementType element_type(const BodyDef& b) {
  if (b.element == "hex8" || b.element == "hex8_full") return ElementType::hex8;
  if (b.element == "quad4") return ElementType::quad4;
  if (b.element == "tet4") return ElementType::tet4;
  if (b.element == "tri3") return ElementType::tri3;
  throw SceneError(b.where, "element '" + b.element + "' is not implemented");
}

// Reference geometry and mass of one batch; node masses accumulate in `mass`.
// Lumped masses are row sums of the consistent mass, rho int N_I dV: hex8
// and quad4 by 2x2(x2) Gauss (exact), tet4 V / 4, tri3 A / 3 per node;
// axisymmetric 2 pi int N_I r dA (the whole ring), as quad4.
void init_batch(Model& m, ElementBatch& b, double rho, std::vector<double>& mass) {
  const int n = b.size();
  const int npe = b.npe;
  const int dim = is_planar(b.type) ? 2 : 3;
  const std::size_t pts = static_cast<std::size_t>(n) * b.points;
  const bool axi = b.formulation == Formulation::axisymmetric;
  b.grad0.assign(static_cast<std::size_t>(n) * npe * dim, 0.0);
  b.volume0.assign(n, 0.0);
  b.mass_factor.assign(n, 0.0);
  if (axi) b.radius0.assign(n, 0.0);
  b.F.assign(pts, Mat3::Identity());
  b.stress.assign(pts, Vec6::Zero());
  // The first force pass sets it; a material with an equation of state
  // reads it before its update (the bulk viscosity, compute_internal_forces).
  b.wave_speed.assign(pts, materials::reference_wave_speed(m.materials[b.material]));
  b.state.assign(pts * materials::state_size(m.materials[b.material]), 0.0);
  const int hg = b.points > 1 ? 0 : (b.type == ElementType::hex8 ? 12 : b.type == ElementType::quad4 ? 2 : 0);
  b.hg_force.assign(static_cast<std::size_t>(n) * hg, 0.0);
  b.dt_element.assign(n, 0.0);
  if (b.points > 1)
    b.point_ref.assign(pts * 10, 0.0);
  else
    b.point_ref.clear();
  const auto& X = m.info.X;
  for (int e = 0; e < n; ++e) {
    const int* c = &b.conn[static_cast<std::size_t>(npe) * e];
    double x[8], y[8], z[8];
    kernel::gather_corners(X.data(), c, npe, x, y, z);
    double vol = 0;
    double w[8] = {};
    double* g = &b.grad0[static_cast<std::size_t>(npe) * dim * e];
    const int ng = npe * dim;
    switch (b.type) {
      case ElementType::hex8: {
        vol = hex8::volume_gradient(x, y, z, g, g + 8, g + 16);
        hex8::mass_weights(x, y, z, w);
        if (b.points > 1)
          for (int q = 0; q < b.points; ++q) {
            const Mat3 J0 = kernel::hex8_gauss_jacobian(x, y, z, q);
            const double det = J0.determinant();
            if (!(det > 0)) vol = -1;  // refused below
            double* r = &b.point_ref[10 * (static_cast<std::size_t>(e) * b.points + q)];
            Eigen::Map<Mat3> inv0(r);
            inv0 = det > 0 ? Mat3(J0.inverse()) : Mat3::Identity();
            r[9] = det;
          }
        break;
      }
      case ElementType::tet4:
        vol = tet4::volume_gradient(x, y, z, g, g + 4, g + 8);
        for (int i = 0; i < 4; ++i) w[i] = 0.25 * vol;
        break;
      case ElementType::quad4:
      case ElementType::tri3: {
        const bool quad = b.type == ElementType::quad4;
        const double area =
            quad ? quad4::area_gradient(x, y, g, g + 4) : tri3::area_gradient(x, y, g, g + 3);
        double wa[4] = {}, wr[4] = {};
        if (quad) {
          quad4::mass_weights(x, y, wa, wr);
        } else {
          for (int i = 0; i < 3; ++i) wa[i] = area / 3.0;
          tri3::ring_weights(x, area, wr);
        }
        // The same expressions as the kernels' current centroid radius.
        const double rbar =
            quad ? 0.25 * (x[0] + x[1] + x[2] + x[3]) : (1.0 / 3.0) * (x[0] + x[1] + x[2]);
        // The stable-step mass factor on the section's own weights, for
        // both formulations (element_kernel.hpp, stable_length_2d).
        double wmin = wa[0];
        for (int i = 1; i < npe; ++i) wmin = std::min(wmin, wa[i]);
        b.mass_factor[e] = area / wmin;
        if (axi) {
          b.radius0[e] = rbar;
          vol = kTwoPi * rbar * area;
          for (int i = 0; i < npe; ++i) w[i] = kTwoPi * wr[i];
          if (!(rbar > 0)) vol = -1;
        } else {
          vol = m.def.thickness * area;
          for (int i = 0; i < npe; ++i) w[i] = m.def.thickness * wa[i];
        }
        if (area > 0)
          for (int k = 0; k < ng; ++k) g[k] /= area;
        break;
      }
    }
    if (dim == 3) {
      if (vol > 0)
        for (int k = 0; k < ng; ++k) g[k] /= vol;
      double wmin = w[0];
      for (int i = 1; i < npe; ++i) wmin = std::min(wmin, w[i]);
      b.mass_factor[e] = wmin > 0 ? vol / wmin : 0;
      if (vol > 0 && !(wmin > 0)) {
        // int N_I dV <= 0: a hex so distorted that a corner has no mass
        // share (and the stable-step bound none to work with).
        const BodyDef& bd = m.def.bodies[m.bodies[b.body].def_index];
        throw SceneError(bd.mesh.where, "element " + std::to_string(e) + " of body '" + bd.name +
                                            "' is too distorted: a corner's lumped mass int N_I dV "
                                            "is not positive in the reference mesh");
      }
    }
    if (!(vol > 0)) {
      const BodyDef& bd = m.def.bodies[m.bodies[b.body].def_index];
      throw SceneError(bd.mesh.where, "element " + std::to_string(e) + " of body '" + bd.name +
                                          "' has a non-positive volume in the reference mesh" +
                                          (axi ? " (axisymmetric meshes need x >= 0)" : ""));
    }
    b.volume0[e] = vol;
    for (int i = 0; i < npe; ++i) mass[c[i]] += rho * w[i];
  }
}

std::vector<int> select_nodes(const Model& m, const NodeSelectDef& sel,
                              const std::vector<std::map<std::string, std::vector<int>>>& groups) {
  const int b = m.body_index(sel.body);
  if (b < 0) throw SceneError(sel.where, "unknown body '" + sel.body + "'");
  const Body& body = m.bodies[b];
  if (body.type == "rigid")
    throw SceneError(sel.where, "body '" + sel.body +
                                    "' is rigid: it moves as a whole, give its motion (free, fixed "
                                    "or {velocity: [..]}) instead of boundary conditions");
  if (body.type != "deformable")
    throw SceneError(sel.where, "body '" + sel.body + "' has no nodes (it is a " + body.type + ")");
  std::vector<int> out;
  if (sel.has_box) {
    // Inclusive, with a tolerance of 1e-9 of the body's size so that a box
    // face written at a mesh coordinate catches the nodes on it.
    Vec3 lo = m.info.X[body.first_node], hi = lo;
    for (int i = body.first_node; i < body.first_node + body.node_count; ++i) {
      lo = lo.cwiseMin(m.info.X[i]);
      hi = hi.cwiseMax(m.info.X[i]);
    }
    const double tol = 1e-9 * std::max((hi - lo).norm(), 1e-30);
    for (int i = body.first_node; i < body.first_node + body.node_count; ++i) {
      const Vec3& p = m.info.X[i];
      bool in = true;
      for (int k = 0; k < 3; ++k)
        in = in && p[k] >= sel.box_min[k] - tol && p[k] <= sel.box_max[k] + tol;
      if (in) out.push_back(i);
    }
  } else {
    const auto& g = groups[b];
    auto it = g.find(sel.group);
    if (it == g.end()) {
      std::string names;
      for (const auto& [k, v] : g) names += (names.empty() ? "" : ", ") + k;
      throw SceneError(sel.where, "body '" + sel.body + "' has no node group '" + sel.group +
                                      "' (groups: " + (names.empty() ? "none" : names) + ")");
    }
    for (int i : it->second) out.push_back(body.first_node + i);
  }
  if (out.empty())
    throw SceneError(sel.where, "selects no nodes of body '" + sel.body + "'");
  return out;
}

// Penalty springs of a body's boundary nodes, in the way of RADIOSS and
// LS-DYNA (a solid's segment of area A on an element of volume V gets
// k = f K A^2 / V): per unit area facing the contact, scale * M / L with M =
// rho c^2 the dilatational modulus of the adjacent element (its stiffness
// along the contact normal) and L = V / A its depth under the facet; a node
// takes 1/n of each of its n-cornered facets' area vectors (2D: the segment's
// length times the thickness, or 2 pi r, at its midpoint). A node's spring
// is then k = density * (area facing the normal): uniform pressure on a flat
// patch gives uniform penetration (the contact patch test), edge and corner
// nodes carrying their share. Times the scene's penalty.scale.
ContactPair::PenaltySprings penalty_springs(const Model& m, int body, double scale) {
  const Body& b = m.bodies[body];
  ContactPair::PenaltySprings out;
  out.density.assign(b.node_count, 0.0);
  out.area.assign(b.node_count, Vec3::Zero());
  for (int bi : b.batches) {
    const ElementBatch& batch = m.batches[bi];
    const auto& mat = m.materials[batch.material];
    const double modulus = materials::density(mat) * std::pow(materials::reference_wave_speed(mat), 2);
    std::vector<int> conn(batch.conn.begin(), batch.conn.end());
    for (int& n : conn) n -= b.first_node;
    const auto surface = broadphase::extract_boundary(boundary_type(batch.type), conn);
    for (int f = 0; f < surface.facet_count(); ++f) {
      const auto& facet = surface.facets[f];
      const int nf = broadphase::facet_size(facet);
      const int e = surface.facet_element[f];
      Vec3 c[4];
      for (int i = 0; i < nf; ++i) c[i] = m.info.X[b.first_node + facet[i]];
      Vec3 area = facet_area_vector(c, nf);
      if (nf == 2)  // a segment's area: its length times the depth (2 pi r at its midpoint)
        area *= batch.formulation == Formulation::axisymmetric ? kTwoPi * 0.5 * (c[0].x() + c[1].x())
                                                               : m.def.thickness;
      const double A = area.norm();
      if (!(A > 0)) continue;
      const double depth = batch.volume0[e] / A;  // L = V / A
      const double density = scale * modulus / depth;
      for (int i = 0; i < nf; ++i) {
        out.area[facet[i]] += area / nf;
        out.density[facet[i]] = std::max(out.density[facet[i]], density);
      }
    }
  }
  return out;
}

// Mass, centre and inertia of a rigid body's hex8 mesh: the density
// integrated over each element's trilinear map with 3 x 3 x 3 Gauss points
// (exact: the integrands x^2 det J are of degree 4 per direction, within
// the rule's 5). Returns the body at its initial position and velocity.
RigidBody make_rigid_body(const Model& m, int body_index) {
  const Body& body = m.bodies[body_index];
  RigidBody rb;
  rb.body = body_index;
  const BodyDef& bd = m.def.bodies[body_index];
  if (body.ball_radius > 0) {
    // A solid ball: I = 2/5 M R^2 about any axis through the centre.
    rb.mass = m.state.mass[body.first_node];  // 4/3 pi R^3 rho (build_model)
    rb.centre = m.info.X[body.first_node];
    rb.inertia0 = (0.4 * rb.mass * body.ball_radius * body.ball_radius) * Mat3::Identity();
    rb.velocity = rb.velocity_old = bd.initial_velocity;
    rb.omega = rb.omega_old = bd.initial_angular_velocity;
    rb.momentum = rb.inertia0 * rb.omega;
    rb.r0 = {Vec3::Zero()};
    return rb;
  }
  static constexpr double kCorner[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                           {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  const double g = std::sqrt(0.6);
  const double gp[3] = {-g, 0.0, g}, gw[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  double mass = 0;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();  // integral of rho x x^T
  for (int bi : body.batches) {
    const ElementBatch& b = m.batches[bi];
    if (b.type != ElementType::hex8)
      throw SceneError(m.def.bodies[body_index].where, "a rigid body needs a hex8 mesh");
    const double rho = materials::density(m.materials[b.material]);
    for (int e = 0; e < b.size(); ++e) {
      const int* c = &b.conn[8 * e];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          for (int k = 0; k < 3; ++k) {
            const double xi[3] = {gp[i], gp[j], gp[k]};
            Vec3 x = Vec3::Zero();
            Mat3 J = Mat3::Zero();  // dx / dxi
            for (int a = 0; a < 8; ++a) {
              const double* ca = kCorner[a];
              const double f[3] = {1 + xi[0] * ca[0], 1 + xi[1] * ca[1], 1 + xi[2] * ca[2]};
              const Vec3 dN(ca[0] * f[1] * f[2] / 8, f[0] * ca[1] * f[2] / 8, f[0] * f[1] * ca[2] / 8);
              const Vec3& X = m.info.X[c[a]];
              x += (f[0] * f[1] * f[2] / 8) * X;
              J += X * dN.transpose();
            }
            const double dm = rho * J.determinant() * gw[i] * gw[j] * gw[k];
            mass += dm;
            first += dm * x;
            second += dm * x * x.transpose();
          }
    }
  }
  rb.mass = mass;
  rb.centre = first / mass;
  const Mat3 central = second - mass * rb.centre * rb.centre.transpose();
  rb.inertia0 = central.trace() * Mat3::Identity() - central;  // I = int rho (|r|^2 1 - r r^T)
  rb.velocity = rb.velocity_old = bd.initial_velocity;
  rb.omega = rb.omega_old = bd.initial_angular_velocity;
  rb.momentum = rb.inertia0 * rb.omega;
  rb.r0.resize(body.node_count);
  for (int i = 0; i < body.node_count; ++i) rb.r0[i] = m.info.X[body.first_node + i] - rb.centre;
  return rb;
}

}  // namespace

void NodalState::resize(int n) {
  for (auto* a : {&x, &v, &v_old, &v_star, &f_int, &f_hg, &f_ext, &f_contact, &f_int_old,
                  &f_hg_old, &f_ext_old, &fc_normal, &fc_tangent, &fc_surface_velocity,
                  &fc_normal_old, &fc_tangent_old, &fc_surface_velocity_old})
    a->assign(n, Vec3::Zero());
  mass.assign(n, 0.0);
  inv_mass.assign(n, 0.0);
}

void init_reference(Model& m) {
  const int nodes = m.state.size();
  std::vector<double> mass(nodes, 0.0);
  for (auto& b : m.batches) init_batch(m, b, materials::density(m.materials[b.material]), mass);
  for (int i = 0; i < nodes; ++i) {
    m.state.mass[i] = mass[i];
    m.state.inv_mass[i] = mass[i] > 0 ? 1.0 / mass[i] : 0.0;
    m.state.x[i] = m.info.X[i];
  }
}

int Model::element_count() const {
  int n = 0;
  for (const auto& b : batches) n += b.size();
  return n;
}

int Model::body_index(const std::string& name) const {
  for (int i = 0; i < static_cast<int>(bodies.size()); ++i)
    if (bodies[i].name == name) return i;
  return -1;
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
  const Formulation form = def.dimension == Dimension::three_d      ? Formulation::solid
                           : def.dimension == Dimension::plane_strain ? Formulation::plane_strain
                                                                      : Formulation::axisymmetric;

  // Meshes first: node numbering is body after body.
  std::vector<Mesh> meshes(def.bodies.size());
  std::vector<std::map<std::string, std::vector<int>>> groups(def.bodies.size());
  int nodes = 0;
  for (std::size_t bi = 0; bi < def.bodies.size(); ++bi) {
    const BodyDef& bd = def.bodies[bi];
    Body body;
    body.name = bd.name;
    body.type = bd.type;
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
        const MeshFile file = read_mesh_file(bd.mesh.file, bd.mesh.where);
        meshes[bi] = select_mesh(file, element_type(bd), bd.mesh.blocks, bd.mesh.where);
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
    } else {
      throw SceneError(bd.where, "body type '" + bd.type + "' is not implemented");
    }
    m.bodies.push_back(body);
  }

  m.state.resize(nodes);
  m.info.X.assign(nodes, Vec3::Zero());
  m.info.body.assign(nodes, 0);
  m.info.constraint.assign(nodes, {0, 0, 0});
  m.info.prescribed.assign(nodes, Vec3::Zero());
  for (std::size_t bi = 0; bi < def.bodies.size(); ++bi) {
    Body& body = m.bodies[bi];
    if (body.type != "deformable" && body.type != "rigid") continue;
    const BodyDef& bd = def.bodies[bi];
    const Mesh& mesh = meshes[bi];
    for (int i = 0; i < body.node_count; ++i) {
      m.info.X[body.first_node + i] = mesh.nodes[i];
      m.info.body[body.first_node + i] = static_cast<int>(bi);
    }
    if (body.ball_radius > 0) continue;  // no elements
    int mat = -1;
    for (std::size_t k = 0; k < def.materials.size(); ++k)
      if (def.materials[k].name == bd.material) mat = static_cast<int>(k);
    if (mat < 0) throw SceneError(bd.where, "unknown material '" + bd.material + "'");
    ElementBatch b;
    b.type = mesh.type;
    b.formulation = form;
    b.body = static_cast<int>(bi);
    b.material = mat;
    b.hourglass = bd.hourglass;
    b.rigid = body.type == "rigid";
    b.npe = nodes_per_element(mesh.type);
    if (bd.element == "hex8_full") b.points = 8;
    // Constant-strain and fully integrated elements have no hourglass modes
    // (the loader refuses an hourglass model for them).
    if (bd.element != "hex8" && bd.element != "quad4") b.hourglass.model = HourglassDef::Model::none;
    b.conn = mesh.connectivity;
    for (int& c : b.conn) c += body.first_node;
    body.batches.push_back(static_cast<int>(m.batches.size()));
    m.batches.push_back(std::move(b));
  }
  init_reference(m);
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
    if (body.type != "deformable" && body.type != "rigid") continue;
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
  }

  // Node -> corner CSR, corners in increasing slot order.
  std::size_t corners = 0;
  for (auto& b : m.batches) {
    b.corner_offset = corners;
    corners += b.conn.size();
  }
  m.node_corner_start.assign(nodes + 1, 0);
  for (const auto& b : m.batches)
    for (int c : b.conn) ++m.node_corner_start[c + 1];
  for (int i = 0; i < nodes; ++i) m.node_corner_start[i + 1] += m.node_corner_start[i];
  m.corner_of_node.assign(corners, 0);
  std::vector<int> fill(m.node_corner_start.begin(), m.node_corner_start.end() - 1);
  for (const auto& b : m.batches)
    for (std::size_t k = 0; k < b.conn.size(); ++k)
      m.corner_of_node[fill[b.conn[k]]++] = b.corner_offset + k;
  m.corner_f_int.assign(corners, Vec3::Zero());
  m.corner_f_hg.assign(corners, Vec3::Zero());

  // Constraints. Axisymmetric: nodes on the axis (x = 0) cannot move radially.
  if (def.dimension == Dimension::axisymmetric)
    for (int i = 0; i < nodes; ++i)
      if (m.info.X[i].x() == 0.0) m.info.constraint[i][0] = 1;
  if (def.dimension != Dimension::three_d)
    for (int i = 0; i < nodes; ++i) m.info.constraint[i][2] = 1;  // 2D: z stays 0
  for (const auto& bc : def.boundary_conditions) {
    for (int i : select_nodes(m, bc.nodes, groups)) {
      for (int k = 0; k < 3; ++k) {
        if (bc.has_velocity) {
          if (def.dimension != Dimension::three_d && k == 2) continue;
          m.info.constraint[i][k] = 2;
          m.info.prescribed[i][k] = bc.velocity[k];
        } else if (bc.fix[k]) {
          m.info.constraint[i][k] = 1;
        }
      }
    }
  }
  // Rigid bodies: fixed or moving ones are their nodes' constraints (every
  // component); free ones get their six degrees of freedom.
  m.rigid_of_node.assign(nodes, -1);
  for (std::size_t bi = 0; bi < def.bodies.size(); ++bi) {
    const Body& body = m.bodies[bi];
    if (body.type != "rigid") continue;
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
    if (a < 0 || b < 0)
      throw SceneError(cd.where, "unknown body '" + (a < 0 ? cd.a : cd.b) + "'");
    // A rigid body has a mesh: it meets other bodies through its facets and
    // surfaces through its nodes, as a deformable one does.
    const bool a_def = m.bodies[a].type != "surface", b_def = m.bodies[b].type != "surface";
    const bool rigid = m.bodies[a].type == "rigid" || m.bodies[b].type == "rigid";
    if (rigid && cd.method == "penalty")
      throw SceneError(cd.where, "penalty contact with a rigid body is not implemented (use bipotential)");
    if (rigid && cd.orthotropic && cd.mu1 != cd.mu2)
      throw SceneError(cd.where, "orthotropic friction with a rigid body is not implemented");
    ContactPair p;
    const bool a_ball = m.bodies[a].ball_radius > 0, b_ball = m.bodies[b].ball_radius > 0;
    if (a_def && b_def && (a_ball || b_ball)) {
      // A ball meets a deformable body's nodes; rigid against rigid (a
      // mesh or another ball) has no contact search yet.
      const int ball = a_ball ? a : b, other = a_ball ? b : a;
      if (a == b) throw SceneError(cd.where, "a rigid ball has no self-contact");
      if (m.bodies[other].type == "rigid")
        throw SceneError(cd.where,
                         "contact between two rigid bodies ('" + cd.a + "' and '" + cd.b +
                             "') is not implemented (one of them can be a type: surface)");
      p.kind = ContactPair::Kind::ball;
      p.a = other;
      p.b = ball;
      // The facets the ball's centre meets (detect_contacts.cpp): those
      // wider than the ball (corner 0 to the farthest corner, reference
      // mesh); under smaller ones the body's nodes hold it.
      const Body& body = m.bodies[other];
      for (const auto& f : body_boundary(m, body).facets) {
        double reach = 0;
        for (int k = 1; k < 4 && f[k] >= 0; ++k)
          reach = std::max(
              reach, (m.info.X[body.first_node + f[k]] - m.info.X[body.first_node + f[0]]).norm());
        if (reach > m.bodies[ball].ball_radius) p.ball_facets.push_back(f);
      }
    } else if (a_def && b_def) {
      p.kind = ContactPair::Kind::bodies;
      p.a = a;
      p.b = b;
    } else if (a_def || b_def) {
      p.kind = ContactPair::Kind::surface;
      p.a = a_def ? a : b;
      p.b = a_def ? b : a;
    } else {
      throw SceneError(cd.where, "contact between '" + cd.a + "' and '" + cd.b +
                                     "': two analytic surfaces cannot touch anything");
    }
    if (cd.method == "penalty") {
      if (p.kind == ContactPair::Kind::bodies && p.a == p.b)
        throw SceneError(cd.where, "penalty self-contact is not implemented (use bipotential)");
      p.penalty = true;
      p.penalty_scale = cd.penalty_scale;
      p.springs_a = penalty_springs(m, p.a, cd.penalty_scale);
      if (p.kind == ContactPair::Kind::bodies) p.springs_b = penalty_springs(m, p.b, cd.penalty_scale);
    }
    p.mu = cd.mu1;
    p.orthotropic = cd.orthotropic && cd.mu1 != cd.mu2;
    p.mu2 = cd.mu2;
    p.friction_direction = cd.friction_direction;
    p.name = cd.a + "~" + cd.b;
    m.contacts.push_back(p);
  }
  return m;
}

}  // namespace impact
