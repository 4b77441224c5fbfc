// Small builders shared by the engine tests: scenes written in code, without
// the YAML loader, so that element and stage tests do not depend on it.
#pragma once

#include <string>

#include "model/model.hpp"
#include "scene/scene_def.hpp"

namespace impact::test {

inline MaterialDef material(const std::string& model, double rho, double E, double nu) {
  MaterialDef m;
  m.name = "mat";
  m.model = model;
  m.density = rho;
  m.young = E;
  m.poisson = nu;
  return m;
}

// A scene with one deformable box (3d, hex8) or rectangle (2D, quad4) body.
inline SceneDef block_scene(Dimension dim, Vec3 size, std::array<int, 3> cells,
                            MaterialDef mat = material("elastic", 1000, 1e9, 0.3)) {
  SceneDef s;
  s.file = "test.yaml";
  s.dimension = dim;
  s.end_time = 1e-3;
  s.materials.push_back(mat);
  BodyDef b;
  b.name = "block";
  b.type = "deformable";
  b.material = mat.name;
  b.mesh.generate = dim == Dimension::three_d ? "box" : "rectangle";
  b.mesh.size = size;
  b.mesh.cells = cells;
  b.element = dim == Dimension::three_d ? "hex8" : "quad4";
  s.bodies.push_back(b);
  s.output.frames = 0;
  return s;
}

inline void add_plane(SceneDef& s, const std::string& name, Vec3 point, Vec3 normal, double mu) {
  BodyDef w;
  w.name = name;
  w.type = "surface";
  w.shape.kind = "plane";
  w.shape.point = point;
  w.shape.normal = normal;
  s.bodies.push_back(w);
  ContactDef c;
  c.a = s.bodies[0].name;
  c.b = name;
  c.mu1 = c.mu2 = mu;
  s.contacts.push_back(c);
}

}  // namespace impact::test
