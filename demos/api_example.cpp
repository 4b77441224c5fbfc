// Embedding impact: a scene built in code (no YAML), run step by step, its
// energies read as it goes. Build: the `api_example` target
// (cmake --build --preset release --target api_example), run:
// ./build/release/demos/api_example
#include <cstdio>

#include "run/simulation.hpp"
#include "setup/build_model.hpp"

int main() {
  using namespace impact;
  SceneDef scene;
  scene.file = "api_example";  // names the scene in messages
  scene.title = "a steel cube dropped on a plane, in code";
  scene.end_time = 50e-6;
  scene.gravity = Vec3(0, 0, -9.81);

  MaterialDef steel;
  steel.name = "steel";
  steel.model = "elastic";
  steel.density = 7850;
  steel.young = 210e9;
  steel.poisson = 0.3;
  scene.materials.push_back(steel);

  BodyDef cube;
  cube.name = "cube";
  cube.type = "deformable";
  cube.material = "steel";
  cube.mesh.generate = "box";
  cube.mesh.size = Vec3(0.01, 0.01, 0.01);
  cube.mesh.cells = {6, 6, 6};
  cube.mesh.origin = Vec3(0, 0, 1e-6);
  cube.element = "hex8";
  cube.initial_velocity = Vec3(0, 0, -20);
  scene.bodies.push_back(cube);

  BodyDef floor;
  floor.name = "floor";
  floor.type = "surface";
  floor.shape.kind = "plane";
  floor.shape.point = Vec3::Zero();
  floor.shape.normal = Vec3::UnitZ();
  scene.bodies.push_back(floor);

  ContactDef contact;
  contact.a = "cube";
  contact.b = "floor";
  contact.mu1 = contact.mu2 = 0.2;
  scene.contacts.push_back(contact);

  try {
    // No outputs on disk (write = false); RunOptions{dir, quiet, write, threads}.
    Simulation sim(build_model(scene), RunOptions{"", true, false, 0});
    std::printf("stable step %.3g s\n", sim.stable_step());
    sim.on_step = [](const Simulation& s) {
      if (s.times().step % 20 != 0) return;
      const Energies& e = s.energies();
      std::printf("t = %8.3g s  kinetic %.5g J  internal %.5g J  contact %.5g J  error %.2g\n",
                  s.times().t, e.kinetic, e.internal, e.contact_work, e.error);
    };
    const RunResult r = sim.run();
    std::printf("%s after %ld steps, final energy error %.3g\n", r.status.c_str(), r.steps,
                r.energies.error);
    return r.exit_code;
  } catch (const SceneError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
