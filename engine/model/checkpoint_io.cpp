#include "model/checkpoint_io.hpp"

#include <fstream>
#include <iterator>

#include "model/model.hpp"
#include "model/model_arrays.hpp"

namespace impact {

void ByteSource::fail_section(const char* section) const {
  fail(std::string("damaged or of another format: expected section '") + section + "'");
}

template <>
struct Bitwise<AnalyticSurface> : std::true_type {};  // Vec3s, doubles, an enum and a bool
template <>
struct Bitwise<Model::ContactMemory> : std::true_type {};  // a key and a Vec3

namespace {

// The changing part of a free rigid body.
struct RigidState {
  Vec3 centre;
  Mat3 rotation;
  Vec3 velocity, momentum, omega, velocity_old, omega_old, contact_torque, contact_torque_old;
};

}  // namespace
template <>
struct Bitwise<RigidState> : std::true_type {};  // Vec3s and a Mat3
namespace {

class Fnv1a {
 public:
  void add(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      h_ ^= p[i];
      h_ *= 0x100000001b3ull;  // the 64-bit FNV prime
    }
  }
  template <class T>
  void add_vector(const std::vector<T>& v) {
    const std::uint64_t n = v.size();
    add(&n, sizeof n);
    if (n > 0) add(v.data(), n * sizeof(T));
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ull;  // the 64-bit FNV offset basis
};

}  // namespace

void save_model_state(const Model& m, ByteSink& out) {
  out.tag("NODES   ");
  for_each_nodal_array(m.state, [&](const auto& a, const char*) { out.put_vector(a); });
  out.put_vector(m.info.constraint);
  out.put_vector(m.info.prescribed);
  out.tag("BATCHES ");
  for (const ElementBatch& b : m.batches)
    for_each_batch_array(b, [&](const auto& a, const char*) { out.put_vector(a); });
  out.tag("BODIES  ");
  for (const Body& b : m.bodies) {
    out.put(b.surface);
    out.put(b.velocity);
  }
  for (const ContactPair& p : m.contacts) {
    out.put(p.normal_force);
    out.put(p.tangential_force);
    out.put(p.active);
  }
  out.tag("RIGID   ");
  for (const RigidBody& r : m.rigid)
    out.put(RigidState{r.centre, r.rotation, r.velocity, r.momentum, r.omega, r.velocity_old,
                       r.omega_old, r.contact_torque, r.contact_torque_old});
  // The rod nodes' rotational state (model.hpp RodNodes); the elements'
  // resultants are recomputed by the next step's force evaluation from x
  // and q, as the solids' internal forces are.
  out.tag("RODS    ");
  const RodNodes& rn = m.rod_nodes;
  out.put_vector(rn.q);
  for (const auto* v : {&rn.L, &rn.omega, &rn.omega_old, &rn.m_int, &rn.m_ext, &rn.m_int_old,
                        &rn.m_ext_old, &rn.m_contact, &rn.m_contact_old, &rn.prescribed})
    out.put_vector(*v);
  out.put_vector(rn.constraint);
  out.tag("CONTACT ");
  out.put_vector(m.contact_memory);
  out.put(m.last_contact_dt);
  out.put_vector(m.corner_f_int);
  out.put_vector(m.corner_f_hg);
}

void load_model_state(Model& m, ByteSource& in) {
  const std::size_t n = m.state.x.size();
  in.expect("NODES   ");
  for_each_nodal_array(m.state, [&](auto& a, const char* what) { in.get_vector(a, n, what); });
  in.get_vector(m.info.constraint, n, "constraints");
  in.get_vector(m.info.prescribed, n, "prescribed velocities");
  in.expect("BATCHES ");
  for (ElementBatch& b : m.batches)
    for_each_batch_array(b, [&](auto& a, const char* what) { in.get_vector(a, a.size(), what); });
  in.expect("BODIES  ");
  for (Body& b : m.bodies) {
    b.surface = in.get<AnalyticSurface>();
    b.velocity = in.get<Vec3>();
  }
  for (ContactPair& p : m.contacts) {
    p.normal_force = in.get<double>();
    p.tangential_force = in.get<Vec3>();
    p.active = in.get<int>();
  }
  in.expect("RIGID   ");
  for (RigidBody& r : m.rigid) {
    const auto s = in.get<RigidState>();
    r.centre = s.centre;
    r.rotation = s.rotation;
    r.velocity = s.velocity;
    r.momentum = s.momentum;
    r.omega = s.omega;
    r.velocity_old = s.velocity_old;
    r.omega_old = s.omega_old;
    r.contact_torque = s.contact_torque;
    r.contact_torque_old = s.contact_torque_old;
  }
  in.expect("RODS    ");
  RodNodes& rn = m.rod_nodes;
  const std::size_t rods = rn.node.size();
  in.get_vector(rn.q, rods, "rod orientations");
  for (auto* v : {&rn.L, &rn.omega, &rn.omega_old, &rn.m_int, &rn.m_ext, &rn.m_int_old,
                  &rn.m_ext_old, &rn.m_contact, &rn.m_contact_old, &rn.prescribed})
    in.get_vector(*v, rods, "rod spins and moments");
  in.get_vector(rn.constraint, rods, "rod constraints");
  in.expect("CONTACT ");
  in.get_vector(m.contact_memory);
  m.last_contact_dt = in.get<double>();
  in.get_vector(m.corner_f_int, m.corner_f_int.size(), "corner forces");
  in.get_vector(m.corner_f_hg, m.corner_f_hg.size(), "corner hourglass forces");
}

std::uint64_t model_fingerprint(const Model& m) {
  Fnv1a h;
  {
    // The scene's text as it is now; an unreadable file hashes as empty
    // (the model's own arrays below still tell most models apart).
    std::ifstream f(m.def.file, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    h.add_vector(std::vector<char>(text.begin(), text.end()));
  }
  for (const std::string& o : m.def.overrides) h.add_vector(std::vector<char>(o.begin(), o.end()));
  h.add_vector(m.info.X);
  h.add_vector(m.state.mass);
  for (const ElementBatch& b : m.batches) {
    h.add_vector(b.conn);
    h.add_vector(b.volume0);
  }
  for (const RodBatch& r : m.rods) {
    h.add_vector(r.conn);
    h.add_vector(r.L0);
  }
  return h.value();
}

}  // namespace impact
