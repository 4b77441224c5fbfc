// `motion: {table}` and `motion: {rotation}` (SCENE.md, "Additions of the
// second wave"), of boundary conditions and surfaces: the two forms and
// their checks; the kinematics are geometry/motion_law.hpp's.
#include <cmath>

#include "scene/scene_reader.hpp"

namespace impact::scene_reader {

// table: [[t, vx, vy, vz], ...]: at least one row of 4 numbers, t strictly
// increasing (a repeated t would make the velocity jump with no interval to
// interpolate on), each velocity within ranges::kSpeed, vz = 0 in 2D.
void SceneReader::read_motion_table(MotionDef& motion, const Value& v) {
  if (!v.is_list() || v.items().empty())
    v.fail("expected rows [[t, vx, vy, vz], ...] (at least one), got " + v.shown());
  motion.kind = MotionDef::Kind::table;
  for (const Value& row : v.items()) {
    if (!row.is_list() || row.items().size() != 4)
      row.fail("expected a row [t, vx, vy, vz] (4 numbers), got " + row.shown());
    const std::vector<double> x = row.numbers(4, 4);
    if (!motion.table.empty() && !(x[0] > motion.table.back()[0]))
      row.items()[0].fail("t must increase from row to row (" +
                          number_text(motion.table.back()[0]) + " then " + number_text(x[0]) +
                          ")");
    const Vec3 speed(x[1], x[2], x[3]);
    if (!(speed.stableNorm() <= ranges::kSpeed.hi))
      row.fail("velocity magnitude must be in " + ranges::kSpeed.text() + ", got " +
               number_text(speed.stableNorm()));
    if (planar() && x[3] != 0)
      row.items()[3].fail("must be 0 in a " + dimension_name() +
                          " scene (z is out of the plane), got " + row.items()[3].scalar());
    motion.table.push_back({x[0], x[1], x[2], x[3]});
  }
}

// rotation: {point, axis, angular_velocity}: the axis through the point
// (z in 2D; refused in axisymmetric scenes, whose plane is a meridian:
// a rigid rotation in it is no motion of the revolved body).
void SceneReader::read_motion_rotation(MotionDef& motion, const Value& v) {
  if (s_.dimension == Dimension::axisymmetric)
    v.fail("a rotation is not available in an axisymmetric scene (the plane is a meridian "
           "section; give a table)");
  const Map r(v, {"point", "axis", "angular_velocity"}, "for a rotation");
  motion.kind = MotionDef::Kind::rotation;
  motion.point = position(r.get("point"));
  motion.axis = axis_direction(r.get("axis"));
  const Value w = r.get("angular_velocity");
  motion.angular_velocity = w.number();
  if (!ranges::kAngularSpeed.contains(std::abs(motion.angular_velocity)))
    w.fail("magnitude must be in " + ranges::kAngularSpeed.text() + ", got " +
           number_text(std::abs(motion.angular_velocity)));
}

// The motion map of a boundary condition ({table} or {rotation}) or of a
// surface (also {velocity} alone, or beside a rotation: the axis point's).
// Returns false for a surface's plain {velocity}.
bool SceneReader::read_motion_law(MotionDef& motion, const Map& m) {
  const auto table = m.find("table");
  const auto rotation = m.find("rotation");
  const auto velocity = m.find("velocity");
  if (table && rotation) rotation->fail("give table or rotation, not both");
  if (table && velocity)
    velocity->fail("a table gives the velocity: give table or velocity, not both");
  if (table) read_motion_table(motion, *table);
  if (rotation) read_motion_rotation(motion, *rotation);
  return table || rotation;
}

}  // namespace impact::scene_reader
