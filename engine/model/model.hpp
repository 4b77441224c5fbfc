// The model the engine runs: nodal state (structure of arrays, hot apart from
// cold), element batches of one family and one material, analytic surfaces,
// constraints, contact pairs and the run settings. All state lives in plain
// arrays owned by these few structs (checkpointing will write them as is).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/analytic_surface.hpp"
#include "geometry/motion_law.hpp"
#include "failure.hpp"
#include "material_model.hpp"
#include "mesh/mesh.hpp"
#include "scene/scene_def.hpp"

namespace impact {

using Mat3 = Eigen::Matrix3d;
using Vec6 = materials::Vec6;

// Hot nodal data, touched every step. Three components always (2D keeps z = 0).
struct NodalState {
  std::vector<Vec3> x;          // current position x^n
  std::vector<Vec3> v;          // velocity v^{n-1/2} before the step, v^{n+1/2} after
  std::vector<Vec3> v_old;      // v^{n-1/2}, kept through the step
  std::vector<Vec3> v_star;     // predicted velocity before contact
  std::vector<Vec3> f_int;      // internal force (stress + bulk viscosity) at x^n
  std::vector<Vec3> f_hg;       // hourglass force at x^n
  std::vector<Vec3> f_ext;      // external force: gravity, loads, constraint reactions
  std::vector<Vec3> f_contact;  // contact force (impulse / dt), output and probes
  // Its normal and tangential parts and the velocity of the surface it came
  // from, now and at the previous step, for the trapezoidal contact work.
  std::vector<Vec3> fc_normal, fc_tangent, fc_surface_velocity;
  std::vector<Vec3> fc_normal_old, fc_tangent_old, fc_surface_velocity_old;
  std::vector<double> mass;
  std::vector<double> inv_mass;
  // Previous step's forces, for the trapezoidal energy integrals.
  std::vector<Vec3> f_int_old, f_hg_old, f_ext_old;

  int size() const { return static_cast<int>(x.size()); }
  void resize(int n);
};

// Cold nodal data.
struct NodalInfo {
  std::vector<Vec3> X;    // reference position
  std::vector<int> body;  // owning body
  // Per component: 0 free, 1 fixed, 2 prescribed velocity (value in prescribed).
  std::vector<std::array<std::uint8_t, 3>> constraint;
  std::vector<Vec3> prescribed;
};

enum class Formulation { solid, plane_strain, axisymmetric };

// One family, one material, one formulation: dispatch happens once per batch.
// Kernels (compute_internal_forces.cpp): hex8 and quad4 one-point with
// hourglass control, tet4 and tri3 constant strain, and hex8 with points = 8
// (hex8_full: 2x2x2 Gauss points, F-bar mean dilatation).
struct ElementBatch {
  ElementType type = ElementType::hex8;
  Formulation formulation = Formulation::solid;
  int body = 0;
  int material = 0;
  HourglassDef hourglass;
  int npe = 8;                  // nodes per element
  int points = 1;               // integration points per element (8 for hex8_full)
  std::vector<int> conn;        // global node ids, npe per element
  std::vector<double> grad0;    // reference uniform gradient, dim*npe per element (b_aI, a major)
  std::vector<double> volume0;  // reference volume (2D: area x thickness or 2 pi r A)
  std::vector<double> radius0;  // axisymmetric: reference centroid radius
  // Stable-step mass factor k_e = V0 / min_I w_I (w_I the element's lumped
  // mass weight of corner I; 8 for a parallelepiped hex, 4 for a tet). See
  // stable_length() in compute_internal_forces.cpp.
  std::vector<double> mass_factor;
  // hex8_full: per Gauss point the inverse reference Jacobian (dxi/dX, 9,
  // column major) and the reference volume weight w_q det J0_q, 10 per point.
  std::vector<double> point_ref;
  // Per integration point (element e, point q at e * points + q).
  std::vector<Mat3> F;
  std::vector<Vec6> stress;   // Cauchy stress, material part (no bulk viscosity)
  std::vector<double> state;  // material history, state_size per point
  std::vector<double> wave_speed;
  // Per element.
  std::vector<double> hg_force;    // stiffness hourglass generalised forces (12 hex8, 2 quad4)
  std::vector<double> dt_element;  // stable step of each element
  bool rigid = false;              // a rigid body's mesh: no forces, no step (shape and mass only)
  std::size_t corner_offset = 0;   // first slot of this batch in the corner arrays
  // Erosion (README "Failure and erosion", elements/erosion.cpp): the
  // material's failure law and erosion step, and per element whether it is
  // live (1), eroded (0) or eroding in this step's pass (2), empty when the
  // batch cannot erode; per point the damage D (failure only) and the
  // plastic strain it was last accumulated at.
  materials::Failure failure;
  double erosion_min_time_step = 0;
  std::vector<std::uint8_t> alive;
  std::vector<double> damage, damage_strain;

  int size() const { return static_cast<int>(conn.size()) / npe; }
  bool erodes() const { return !alive.empty(); }
  // An element that still carries stress (every element of a batch that cannot erode).
  bool live(int e) const { return alive.empty() || alive[e] == 1; }
  // The scene's name of the element: hex8, hex8_full, quad4, tet4, tri3.
  const char* element_label() const { return points == 8 ? "hex8_full" : element_name(type); }
  // Reference volume weight of point q of element e (1-point: the element's volume0).
  double point_weight(int e, int q) const {
    return points == 1 ? volume0[e]
                       : point_ref[10 * (static_cast<std::size_t>(e) * points + q) + 9];
  }
};

// The elements of one rod body (element: rod, issue 15; the kernel is
// elements/rod.hpp, the pass elements/rod_forces.cpp). Its nodes are
// ordinary nodes (positions, velocities, masses, f_int, constraints in
// NodalState / NodalInfo) and rod nodes (RodNodes: orientation, spin,
// moments): rod node first_rod_node + j is node conn[...] of the body's
// local node j.
struct RodBatch {
  int body = 0;
  int material = 0;
  int first_rod_node = 0, node_count = 0;
  // Section (rod::RodSection): area, I1, I2, J, shear factor; the radius
  // that the frames show (a rectangle: the half diagonal).
  double area = 0, I1 = 0, I2 = 0, J = 0, shear_factor = 1, radius = 0;
  // Stiffnesses (rod::RodStiffness): EA, GA1, GA2, EI1, EI2, GJ.
  double EA = 0, GA1 = 0, GA2 = 0, EI1 = 0, EI2 = 0, GJ = 0;
  double density = 0;
  bool closed = false;
  // Per element: global node ids a, b (2 per element); the reference
  // length and strains (rod::reference_state of the initial frames).
  std::vector<int> conn;
  std::vector<double> L0;
  std::vector<Vec3> Gamma0, kappa0;
  // Per element, at x^n: the material resultants N (shear 1, 2, axial 3)
  // and M (bending 1, 2, torsion 3) in the midpoint frame, the stable
  // step, and the gradient of W at the nodes (force, moment at a and b:
  // 4 per element), gathered per node in element order.
  std::vector<Vec3> N, M, node_terms;
  std::vector<double> dt_element;
  int size() const { return static_cast<int>(conn.size()) / 2; }
};

// The rotational state of the rod nodes (all rods, body after body).
// Central difference on the spatial angular momentum (step/rod_rotations.cpp):
// L^{n+1/2} = L^{n-1/2} + dt_n (m_ext - m_int)^n,
// omega^{n+1/2} = R^n J^-1 R^nT L^{n+1/2}, q^{n+1} = exp(dt omega^{n+1/2}) q^n.
struct RodNodes {
  std::vector<int> node;        // its global node id
  std::vector<Eigen::Quaterniond> q;  // orientation, unit: R(q) = [d1 d2 d3]
  std::vector<Vec3> inertia;    // lumped rotational inertia about d1, d2, d3 (kg m^2)
  std::vector<Vec3> L;          // spatial angular momentum L^{n+1/2} after the step's predict
  std::vector<Vec3> omega;      // spatial angular velocity omega^{n+1/2}
  std::vector<Vec3> omega_old;  // omega^{n-1/2}
  // Internal (gradient of W) and external (constraint reactions) moments at
  // t^n and t^{n-1}, for the trapezoidal work.
  std::vector<Vec3> m_int, m_ext, m_int_old, m_ext_old;
  // The moment of friction on the section (rod contact: the tangential
  // force at the radius from the centreline) at t^n and t^{n-1}, for the
  // trapezoidal work, counted as friction (account_energy.cpp).
  std::vector<Vec3> m_contact, m_contact_old;
  // Per spatial component: 0 free, 1 fixed, 2 prescribed angular velocity.
  std::vector<std::array<std::uint8_t, 3>> constraint;
  std::vector<Vec3> prescribed;
  int size() const { return static_cast<int>(node.size()); }
  // R^n J R^nT: the spatial inertia.
  Mat3 spatial_inertia(int r) const {
    const Mat3 R = q[r].toRotationMatrix();
    return R * inertia[r].asDiagonal() * R.transpose();
  }
};

// Strings stay in the scene layer (scene/): the model holds enums and
// indices, resolved once by setup/, so the step and the history rows
// compare no strings.
enum class BodyType { deformable, rigid, surface };
// The scene's name of a body type (messages, `impact check`).
inline const char* body_type_name(BodyType t) {
  switch (t) {
    case BodyType::deformable:
      return "deformable";
    case BodyType::rigid:
      return "rigid";
    case BodyType::surface:
      return "surface";
  }
  return "deformable";
}

struct Body {
  std::string name;
  BodyType type = BodyType::deformable;
  int first_node = 0, node_count = 0;
  std::vector<int> batches;
  int def_index = 0;  // index in SceneDef::bodies
  // Analytic surface (type == surface); a moving one translates at `velocity`
  // (surface.offset = velocity * t); a rotating one's points move over the
  // step at velocity + velocity_gradient x (an affine field: the chord of its
  // motion law over the step, step/prescribe_motion.cpp).
  AnalyticSurface surface;
  Vec3 velocity = Vec3::Zero();
  Mat3 velocity_gradient = Mat3::Zero();
  Mat3 next_rotation = Mat3::Identity();  // a rotating surface: its frame at t^{n+1}
  Vec3 next_offset = Vec3::Zero();
  // The velocity of the surface's point at x over the step.
  Vec3 surface_velocity(const Vec3& x) const {
    return surface.rotated ? Vec3(velocity + velocity_gradient * x) : velocity;
  }
  // A rigid ball (type: rigid with shape: {sphere}): one node, its centre,
  // and this radius (0 for every other body). It meets surfaces at the
  // centre's distance less R, and other bodies' nodes on the sphere about
  // the centre's current position.
  double ball_radius = 0;
  // Elements of the body eroded so far (README "Failure and erosion").
  long eroded = 0;
};

// A free rigid body (type: rigid, motion: free): six degrees of freedom.
// Its nodes (the mesh, for contact and output) follow x_i = c + R r0_i and
// v_i = V + omega x (x_i - c). Mass, centre and inertia integrate the
// density over the mesh (setup/rigid_bodies.cpp); central difference on the
// momenta: V^{n+1/2} = V^{n-1/2} + dt_n F / M, L^{n+1/2} = L^{n-1/2} + dt_n tau,
// omega = (R I0 R^T)^-1 L, R^{n+1} = exp(dt omega^{n+1/2}) R^n (Rodrigues).
struct RigidBody {
  int body = 0;
  double mass = 0;
  Mat3 inertia0 = Mat3::Identity();  // about the centre, in the reference orientation
  Vec3 centre = Vec3::Zero();
  Mat3 rotation = Mat3::Identity();
  Vec3 velocity = Vec3::Zero();  // V^{n+1/2} after the step's solve
  Vec3 momentum = Vec3::Zero();  // angular momentum L^{n+1/2} about the centre
  Vec3 omega = Vec3::Zero();     // omega^{n+1/2}
  Vec3 velocity_old = Vec3::Zero(), omega_old = Vec3::Zero();  // ^{n-1/2}
  std::vector<Vec3> r0;  // node offsets from the centre, reference orientation
  // A ball's contact torque about its centre at t^n and t^{n-1} (its node
  // is the centre, so the nodal force has no lever arm; account_energy adds
  // this torque's work). Zero for a mesh body.
  Vec3 contact_torque = Vec3::Zero(), contact_torque_old = Vec3::Zero();
  Mat3 inverse_inertia() const { return rotation * inertia0.inverse() * rotation.transpose(); }
  // 1/2 M |V|^2 + 1/2 omega . (R I0 R^T) omega, for a velocity and spin of it.
  double kinetic_energy(const Vec3& V, const Vec3& w) const {
    return 0.5 * mass * V.squaredNorm() +
           0.5 * w.dot(rotation * inertia0 * rotation.transpose() * w);
  }
  // 1/2 M Va . Vb + 1/2 wa . I wb (the balance's product form, account_energy.cpp).
  double kinetic_energy_product(const Vec3& Va, const Vec3& Vb, const Vec3& wa,
                                const Vec3& wb) const {
    return 0.5 * mass * Va.dot(Vb) + 0.5 * wa.dot(rotation * inertia0 * rotation.transpose() * wb);
  }
};

struct ContactPair {
  // surface: a deformable or rigid body (a) against an analytic surface (b);
  // bodies: two deformable bodies, or one with itself (a == b); a rod (a)
  // against a solid's boundary facets (b): the rod's nodes as slave spheres
  // of its radius, one pass (contact/body_contact.hpp);
  // ball: a deformable body's nodes (a) against a rigid ball (b); a rod (a):
  // its centreline segments against the ball (detect_contacts.cpp);
  // rods: two rod bodies, or one with itself (a == b): centreline segment
  // against segment (contact/rod_contact.hpp).
  enum class Kind { surface, bodies, ball, rods };
  Kind kind = Kind::surface;
  // Kind::ball with a rod body a: its segments (global node ids, the rod's
  // element order), whether another segment ends where each starts and the
  // segment that starts where each ends (-1: none), so that a closest point
  // at a node is reported once (detect_contacts.cpp).
  std::vector<std::array<int, 2>> rod_segments;
  std::vector<char> rod_segment_follows;
  std::vector<int> rod_segment_next;
  // Kind::ball: body a's boundary facets wider than the ball (body-local
  // node ids, -1 padded), which it meets between their nodes
  // (detect_contacts.cpp).
  std::vector<std::array<int, 4>> ball_facets;
  // Kind::surface: the nodes of body a that can meet the surface, ascending
  // (global ids): its boundary nodes (an interior node reaches the surface
  // only through an inverted element, which stops the run) that are not
  // fully constrained; every node of a body without elements (a ball).
  // detect_contacts visits these alone (the bar: 2,754 of 17,138 nodes).
  // Kind::ball with an eroding body a: the nodes of its live boundary
  // (empty otherwise: the ball visits all of a's nodes).
  std::vector<int> candidates;
  int a = 0;
  int b = 0;
  // Kind::surface, ball or bodies with a rod body a: its section's radius
  // (a circle's r, a rectangle's half diagonal); the centreline meets the
  // surface, the ball or the facets that far from it (detect_contacts.cpp,
  // body_contact.cpp). Kind::rods: a's and b's (the centrelines meet at
  // their sum). 0 otherwise.
  double rod_radius = 0, rod_radius_b = 0;
  double mu = 0;  // Coulomb coefficient (mu1 when orthotropic)
  bool orthotropic = false;
  double mu2 = 0;
  Vec3 friction_direction = Vec3::UnitX();  // the mu1 direction
  // method: penalty. Per node of body a (and of body b for two bodies), by
  // local id: the spring stiffness per unit of area facing the contact
  // (N/m^3) and the node's outward tributary area vector (m^2) on the
  // reference boundary; the node's spring is k = density * max(0, -area . n)
  // for a contact normal n (setup/penalty_springs.cpp).
  bool penalty = false;
  double penalty_scale = 0.1;
  struct PenaltySprings {
    std::vector<double> density;
    std::vector<Vec3> area;
    double stiffness(int local, const Vec3& n) const {
      return density[local] * std::max(0.0, -area[local].dot(n));
    }
  };
  PenaltySprings springs_a, springs_b;
  std::string name;  // "A~B"
  // Per step, for probes: summed normal and tangential force (N).
  double normal_force = 0;
  Vec3 tangential_force = Vec3::Zero();
  int active = 0;
};

// One history probe (SCENE.md "Outputs"), resolved to indices: a body
// probe's body, a pair probe's contact pair.
struct Probe {
  enum class Quantity {
    bbox,
    velocity,
    angular_velocity,
    position,
    energy,
    normal_force,
    tangential_force,
    eroded,   // BODY.eroded, BODY.eroded_energy (README "Failure and erosion")
    reaction  // BODY.GROUP.fx .. mz (README "Reaction probes")
  };
  Quantity quantity = Quantity::bbox;
  int body = -1;  // body probes; a reaction probe's body
  int pair = -1;  // pair probes (index in Model::contacts)
  // A reaction probe: its group's nodes (global ids, increasing)
  // and those of them that are rod nodes (indices in RodNodes).
  std::vector<int> nodes, rod_nodes;
  bool on_pair() const {
    return quantity == Quantity::normal_force || quantity == Quantity::tangential_force;
  }
};

// A boundary condition's or a surface's `motion: {table}` / `{rotation}`
// (geometry/motion_law.hpp): each step prescribes its nodes' v^{n+1/2}, or
// the surface's velocity, from it (step/prescribed_motion.cpp).
struct PrescribedMotion {
  MotionLaw law;
  std::vector<int> nodes;  // every component of these is prescribed; empty for a surface
  int surface = -1;        // the surface body it moves, or -1
};

struct Model {
  SceneDef def;
  Dimension dimension = Dimension::three_d;
  NodalState state;
  NodalInfo info;
  std::vector<materials::Material> materials;
  std::vector<std::string> material_names;
  std::vector<ElementBatch> batches;
  std::vector<RodBatch> rods;  // element: rod bodies (empty in a scene without rods)
  RodNodes rod_nodes;
  std::vector<Body> bodies;
  std::vector<ContactPair> contacts;
  std::vector<RigidBody> rigid;    // the free rigid bodies
  std::vector<Probe> probes;       // output.probes, in the scene's order
  std::vector<int> rigid_of_node;  // per node: its index in `rigid`, or -1
  std::vector<PrescribedMotion> motions;  // in the scene's order
  Vec3 gravity = Vec3::Zero();

  // The impulses of the last step's coupled contacts, by (pair, slave node),
  // sorted: the warm start of the next Gauss-Seidel solve.
  struct ContactMemory {
    std::uint64_t key;
    Vec3 impulse;
  };
  std::vector<ContactMemory> contact_memory;
  double last_contact_dt = 0;  // dt_n of the step that memory comes from

  // Node -> corner CSR for the deterministic gather: the corners (global slot
  // ids) of node i are corner_of_node[node_corner_start[i] .. [i+1]).
  // 32-bit slot ids: a model has fewer than 2^31 corners (build_model
  // refuses more), and 4 bytes a corner instead of 8 is 32 bytes a hex8.
  std::vector<int> node_corner_start;
  std::vector<std::uint32_t> corner_of_node;
  std::vector<Vec3> corner_f_int, corner_f_hg;  // one slot per element corner

  int element_count() const;
  int body_index(const std::string& name) const;  // -1 if absent
  // The body of an element batch as ElementCheck::dt_batch numbers them: a
  // solid batch (>= 0), a rod batch r as -2 - r; -1 for none.
  int body_of_batch(int batch) const {
    return batch >= 0 ? batches[batch].body : batch <= -2 ? rods[-2 - batch].body : -1;
  }
  // The RodBatch of a body (a rod body has one, setup/rod_setup.cpp), or
  // null for a body that is not a rod.
  const RodBatch* rod_of(int body) const {
    for (const RodBatch& r : rods)
      if (r.body == body) return &r;
    return nullptr;
  }
};

// E_0: the kinetic energy of the initial velocities (nodes in order, then
// the free rigid bodies and the rods' spin), the balance's start
// (Simulation).
double initial_kinetic_energy(const Model& m);

}  // namespace impact
