// What the user wrote: the scene of ../shared/SCENE.md as plain structs
// (the *Def naming of STYLE.md). load_scene() fills it and validates every
// key; build_model() turns it into the Model the engine runs. Each Def keeps
// where it came from (SourceRef) so that errors found later, when the model
// is built (a box that selects no nodes, an unknown material name), can still
// name the file, the line and the key.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace impact {

using Vec3 = Eigen::Vector3d;

// Where a value was written: file, 1-based line, dotted key path. A value
// that a --set override put there has line 0 and names the override instead
// (`set_key`, the KEY of "--set KEY=VALUE"); its errors read "--set KEY: ...".
struct SourceRef {
  std::string file;
  int line = 0;
  std::string key;
  std::string set_key = {};  // the "= {}" keeps SourceRef{file, line, key} warning-free
};

// A bad input: the message already names file, line and key. Exit status 2.
class SceneError : public std::runtime_error {
 public:
  SceneError(const SourceRef& where, const std::string& what);
  explicit SceneError(const std::string& full_message) : std::runtime_error(full_message) {}
};

enum class Dimension { three_d, plane_strain, axisymmetric };

struct TimeStepDef {
  double cfl = 0.9;
  std::optional<double> fixed;  // a fixed step instead of cfl * stable step
  bool allow_unstable = false;
  // The most steps a run may take, as estimated from its first step
  // (end_time / the first step): above it the run is refused when it is
  // built (README "Additions": time_step.max_steps).
  double max_steps = kDefaultMaxSteps;
  static constexpr double kDefaultMaxSteps = 1e8;
  SourceRef where;
  SourceRef fixed_where;  // where `fixed` was written (or the --set that gave it)
  SourceRef cfl_where = {};  // where `cfl` was written, if it was
};

// Bulk (artificial) viscosity, linear and quadratic coefficients.
struct BulkViscosityDef {
  double linear = 0.06;
  double quadratic = 1.5;
  SourceRef where = {};
};

// An equation of state for the pressure of a j2_plasticity or johnson_cook
// material (README.md, contract additions): Mie-Gruneisen with the linear
// Us-up Hugoniot Us = c0 + s up and Gruneisen coefficient gamma0
// (materials/eos.hpp); rho0 is the material's density.
struct EosDef {
  std::string model;  // mie_gruneisen
  double c0 = 0, s = 0, gamma0 = 0;
  SourceRef where = {};
};

// failure: {model: plastic_strain, value} | {model: johnson_cook, d1..d5}
// (README "Failure and erosion"; materials/failure.hpp).
struct FailureDef {
  std::string model;  // plastic_strain | johnson_cook
  double value = 0;
  double d1 = 0, d2 = 0, d3 = 0, d4 = 0, d5 = 0;
  SourceRef where = {};
};

struct MaterialDef {
  std::string name;
  // elastic | linear_elastic | neo_hookean | mooney_rivlin | ogden | j2_plasticity
  // | johnson_cook | rigid
  std::string model;
  double density = 0;
  double young = 0;
  double poisson = 0;
  // j2_plasticity
  double yield = 0;
  double hardening = 0;
  // johnson_cook: flow stress (A + B eps^n)(1 + C ln(rate/rate0))(1 - T*^m)
  double A = 0, B = 0, n = 1, C = 0, m = 1;
  double reference_strain_rate = 1.0;
  double melt_temperature = 0, room_temperature = 293.15;
  double specific_heat = 0, taylor_quinney = 0.9;
  // mooney_rivlin
  double c10 = 0, c01 = 0;
  // ogden
  std::vector<double> mu, alpha;
  // mooney_rivlin, ogden: bulk modulus
  double bulk = 0;
  // j2_plasticity, johnson_cook: the pressure from an equation of state
  std::optional<EosDef> eos = {};
  // j2_plasticity, johnson_cook: finite_strain | hypoelastic
  std::string formulation = "finite_strain";
  // j2_plasticity, johnson_cook: when a point breaks (README "Failure and
  // erosion"); any deformable model: erosion.min_time_step (0: none).
  std::optional<FailureDef> failure = {};
  double erosion_min_time_step = 0;
  SourceRef erosion_where = {};
  SourceRef where;
};

struct MeshDef {
  std::string generate;               // box | cylinder | rectangle | disc
  Vec3 size = Vec3::Zero();           // box [lx,ly,lz], rectangle [lx,ly,0]
  std::array<int, 3> cells{1, 1, 1};  // box / rectangle cells
  Vec3 origin = Vec3::Zero();
  double radius = 0;                // cylinder, disc
  double length = 0;                // cylinder
  int axis = 2;                     // cylinder: 0 = x, 1 = y, 2 = z
  int radial = 1;                   // cylinder, disc: cells.radial
  int axial = 1;                    // cylinder: cells.axial
  bool half = false;                // disc: only x >= 0
  std::string file;                 // imported mesh (.msh, .vtu, .vtk), resolved
                                    // against the scene file's folder
  std::vector<std::string> blocks;  // imported mesh: the element blocks to take
  // generate: rod (README "Additions", issue 15): a straight rod of `length`
  // along `axis` from `origin` in `cells` (cells[0]) elements, a polyline
  // (`points`, one element per segment), or a helix about `axis` through
  // origin (helix_radius, helix_pitch per turn, helix_turns; cells[0]
  // elements, 0 = 32 per turn); closed joins the last node to the first.
  enum class RodShape { line, points, helix };
  RodShape rod_shape = RodShape::line;
  std::vector<Vec3> points;
  double helix_radius = 0, helix_pitch = 0, helix_turns = 0;
  bool closed = false;
  SourceRef where;
};

// A rod's cross-section (element: rod): a circle of `radius`, or a
// rectangle `width` (along d1) x `height` (along d2).
struct RodSectionDef {
  double radius = 0, width = 0, height = 0;
  SourceRef where = {};
  bool circle() const { return radius > 0; }
};

struct HourglassDef {
  enum class Model { viscous, stiffness, none };
  Model model = Model::viscous;
  double coefficient = 0.1;
  SourceRef where = {};
};

// An analytic surface as written (analytic_surface.hpp has the conventions
// and make_surface(), the AnalyticSurface the engine projects on).
struct ShapeDef {
  std::string kind;             // plane | sphere | cylinder | parabolic_cylinder
  Vec3 point = Vec3::Zero();    // plane, cylinder (on the axis), parabolic_cylinder (the vertex)
  Vec3 normal = Vec3::UnitZ();  // plane, parabolic_cylinder (at the vertex); unit after loading,
                                // and perpendicular to axis for the parabolic cylinder
  Vec3 center = Vec3::Zero();   // sphere
  double radius = 0;            // sphere, cylinder (m), > 0
  Vec3 axis = Vec3::UnitZ();    // cylinder, parabolic_cylinder: unit after loading; z in 2D
  double curvature = 0;         // parabolic_cylinder (1/m), > 0
  bool inside = false;          // sphere, cylinder: the body is inside the cavity
  SourceRef where;
};

// A body's motion (fixed | {velocity} | free), or a boundary condition's or
// surface's `motion: {table}` / `{rotation}` (SCENE.md, second wave;
// geometry/motion_law.hpp has the kinematics).
struct MotionDef {
  enum class Kind { fixed, velocity, free, table, rotation };
  Kind kind = Kind::fixed;
  Vec3 velocity = Vec3::Zero();  // velocity; rotation: the axis point's (zero if not given)
  std::vector<std::array<double, 4>> table;  // table: [t, vx, vy, vz], t strictly increasing
  Vec3 point = Vec3::Zero();                  // rotation: a point of the axis
  Vec3 axis = Vec3::UnitZ();                  // rotation: unit after loading
  double angular_velocity = 0;                // rotation (rad/s, right-handed about axis)
  SourceRef where = {};
};

struct BodyDef {
  std::string name;
  std::string type;  // deformable | rigid | surface
  std::string material;
  MeshDef mesh;
  std::string element;  // hex8 | hex8_full | tet4 | quad4 | tri3 | rod
  HourglassDef hourglass;
  RodSectionDef section;  // element: rod
  Vec3 translate = Vec3::Zero();
  Vec3 initial_velocity = Vec3::Zero();
  Vec3 initial_angular_velocity = Vec3::Zero();
  ShapeDef shape;    // surfaces, and rigid balls (a sphere)
  MotionDef motion;  // surfaces and rigid bodies
  SourceRef where;
};

struct ContactDef {
  std::string a, b;
  std::string method = "bipotential";  // bipotential | penalty
  double mu1 = 0, mu2 = 0;
  bool orthotropic = false;
  Vec3 friction_direction = Vec3::UnitX();
  double penalty_scale = 0.1;
  // Surfaces that overlap at t = 0 are refused unless this is set (README,
  // contract additions; setup/initial_penetration.cpp).
  bool allow_initial_penetration = false;
  SourceRef where;
};

struct NodeSelectDef {
  std::string body;
  bool has_box = false;
  Vec3 box_min = Vec3::Zero(), box_max = Vec3::Zero();
  std::string group;
  SourceRef where;
};

struct BoundaryConditionDef {
  NodeSelectDef nodes;
  std::array<bool, 3> fix{false, false, false};
  std::array<bool, 3> fix_rotation{false, false, false};  // rx, ry, rz (rods)
  bool has_velocity = false;
  Vec3 velocity = Vec3::Zero();
  bool has_angular_velocity = false;  // rods: prescribed spatial rotation rate (rad/s)
  Vec3 angular_velocity = Vec3::Zero();
  // motion: {table} or {rotation} (kind table | rotation), else kind fixed
  // (none); with a rotation, `velocity` is the axis point's.
  MotionDef motion;
  SourceRef where;
};

struct ProbeDef {
  std::string body;            // body probes; a reaction probe's body (nodes.body)
  std::string pair_a, pair_b;  // pair probes
  std::string quantity;        // body: bbox | velocity | position | energy | angular_velocity
                               //       | eroded
                               // pair: normal_force | tangential_force
                               // nodes: reaction (BODY.GROUP.fx .. mz)
  bool on_nodes = false;       // {nodes: {body, group}, quantity: reaction}
  NodeSelectDef nodes;
  SourceRef where;
};

struct OutputDef {
  std::string dir = "out";
  int frames = 20;
  std::vector<std::string> fields{"displacement", "velocity", "stress"};
  double history_interval = 0;  // 0 = end_time / 200 (load_scene() stores end_time / 200)
  double checkpoint_interval = 0;  // simulated time between checkpoints; 0: none
  std::vector<ProbeDef> probes;
  SourceRef where = {};
  SourceRef dir_where = {};  // where `dir` was written (or would be: the default)
};

struct SceneDef {
  std::string file;  // the scene's path, as given
  std::string title;
  Dimension dimension = Dimension::three_d;
  double thickness = 1.0;  // plane strain only
  double end_time = 0;
  TimeStepDef time_step;
  BulkViscosityDef bulk_viscosity;
  Vec3 gravity = Vec3::Zero();
  std::vector<MaterialDef> materials;
  std::vector<BodyDef> bodies;
  std::vector<ContactDef> contacts;
  std::vector<BoundaryConditionDef> boundary_conditions;
  OutputDef output;
  std::vector<std::string> overrides;  // the --set KEY=VALUE strings applied, in order
};

}  // namespace impact
