// The contacts: and boundary_conditions: sections.
#include "scene/scene_reader.hpp"

namespace impact::scene_reader {

// ---------------------------------------------------------------- contacts

ContactDef SceneReader::read_contact(const Value& v) {
  const Map m(v, {"pair", "method", "friction", "friction_direction", "penalty",
                  "allow_initial_penetration"});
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
  // A rod meets analytic surfaces, rigid balls, solids' facets, other rods
  // and itself (bipotential, isotropic friction: below).
  const BodyDef* rod = a.element == "rod" ? &a : b.element == "rod" ? &b : nullptr;
  c.a = a.name;
  c.b = b.name;

  if (auto x = m.find("method")) c.method = x->choice("contact method", {"bipotential", "penalty"});
  if (auto x = m.find("friction")) {
    if (x->is_list()) {
      if (x->items().size() != 2) x->fail("expected mu or [mu1, mu2], got " + x->shown());
      if (planar())
        x->fail("orthotropic friction [mu1, mu2] needs a 3d scene (a 2D contact has one tangent)");
      c.mu1 = x->items()[0].in(ranges::kFriction);
      c.mu2 = x->items()[1].in(ranges::kFriction);
      c.orthotropic = true;
    } else {
      c.mu1 = c.mu2 = x->in(ranges::kFriction);
    }
  }
  // Read whatever the method or friction: a study that varies those with
  // --set must not have to delete these keys.
  if (auto x = m.find("friction_direction")) c.friction_direction = unit_vector(*x);
  if (auto x = m.find("allow_initial_penetration")) c.allow_initial_penetration = x->boolean();
  if (auto x = m.find("penalty"))
    c.penalty_scale = Map(*x, {"scale"}).get("scale").in(ranges::kPenaltyScale);
  if (rod && c.method == "penalty")
    m.find("method")->fail("penalty contact with the rod '" + rod->name +
                           "' is not implemented (bipotential only)");
  if (rod && c.orthotropic && c.mu1 != c.mu2)
    m.find("friction")
        ->fail("orthotropic friction on the rod '" + rod->name +
               "' is not implemented (give one coefficient)");
  return c;
}

// ----------------------------------------------------- boundary conditions

BoundaryConditionDef SceneReader::read_boundary_condition(const Value& v) {
  const Map m(v, {"nodes", "fix", "velocity", "motion", "angular_velocity"});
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

  const bool rod = body_named(body).element == "rod";
  const auto fix = m.find("fix");
  const auto velocity = m.find("velocity");
  const auto motion = m.find("motion");
  const auto spin = m.find("angular_velocity");
  if (spin && !rod)
    spin->fail("angular_velocity is for rods ('" + sel.body +
               "' has no rotations; use motion: {rotation})");
  if (spin && motion) spin->fail("give motion or angular_velocity, not both");
  if (motion && rod && Map::any(*motion).has("rotation"))
    motion->fail(
        "motion: {rotation} on a rod is not implemented (its sections would have to turn: use "
        "table, velocity, angular_velocity)");
  // fix: translations and rotations; a rod may fix the one and prescribe the other.
  bool fix_translation = false, fix_rotation = false;
  if (fix && fix->is_list())
    for (const Value& c : fix->items()) {
      const std::string t = c.is_scalar() ? c.text() : "";
      (t.size() == 2 && t[0] == 'r' ? fix_rotation : fix_translation) = true;
    }
  if (fix && velocity && fix_translation) velocity->fail("give fix or velocity, not both");
  if (fix && spin && fix_rotation)
    spin->fail("give fix: [rx, ry, rz] or angular_velocity, not both");
  // A motion prescribes every translation; a rod's rotations may be fixed beside it.
  if (fix && motion && (fix_translation || !rod))
    motion->fail("give fix or motion, not both (a motion prescribes every component)");
  if (!fix && !velocity && !motion && !spin)
    m.fail("give fix: [x, y, z] (a subset), velocity: [vx, vy, vz] or motion: {table | rotation}");
  if (motion) {
    const Map forms(*motion, {"table", "rotation"}, "for a boundary condition's motion");
    if (forms.entries().empty())
      forms.fail("give table: [[t, vx, vy, vz], ...] or rotation: {point, axis, angular_velocity}");
    read_motion_law(bc.motion, forms);
    bc.motion.where = motion->where();
    if (bc.motion.kind == MotionDef::Kind::table && velocity)
      velocity->fail("a table gives the velocity: give motion: {table} or velocity, not both");
  }
  if (fix) {
    if (!fix->is_list() || fix->items().empty())
      fix->fail("expected the components to fix, e.g. [x, y], got " + fix->shown());
    for (const Value& c : fix->items()) {
      const std::string name = c.choice("component", {"x", "y", "z", "rx", "ry", "rz"});
      if (name[0] == 'r' && !rod)
        c.fail(name + " is a rotation: rods only ('" + sel.body +
               "' is a solid, its nodes do not rotate)");
      const int i = name.back() - 'x';
      if (i == 2 && planar())
        c.fail("z is not a degree of freedom in a " + dimension_name() + " scene");
      bool& slot = name[0] == 'r' ? bc.fix_rotation[i] : bc.fix[i];
      if (slot) c.fail("listed twice");
      slot = true;
    }
  }
  if (velocity) {
    bc.has_velocity = true;
    bc.velocity = bounded_vector(*velocity, ranges::kSpeed);
  }
  if (spin) {
    bc.has_angular_velocity = true;
    bc.angular_velocity = bounded_vector(*spin, ranges::kAngularSpeed);
  }
  return bc;
}

}  // namespace impact::scene_reader
