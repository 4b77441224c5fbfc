// The output: section: directory, frames and their fields, history
// interval and probes.
#include "scene/scene_reader.hpp"

namespace impact::scene_reader {
namespace {

// The frame fields written (output/write_outputs.cpp); "body" names the
// body in every frame's field data, listed or not. acceleration is not
// written by this version: refused, never ignored.
const Names kFields{"displacement", "velocity",  "stress",   "contact_force", "plastic_strain",
                    "temperature",  "von_mises", "pressure", "body"};
const Names kFieldsLater{"acceleration"};
// eroded: an addition (README "Failure and erosion").
const Names kBodyQuantities{"bbox",   "velocity",         "position",
                            "energy", "angular_velocity", "eroded"};
const Names kPairQuantities{"normal_force", "tangential_force"};
// reaction: an addition (issue 15; README "Reaction probes").
const Names kNodeQuantities{"reaction"};
// The most history rows a run may write (end_time / history_interval).
constexpr double kMaxHistoryRows = 1e8;
// The most checkpoints a run may write (end_time / checkpoint_interval).
constexpr double kMaxCheckpoints = 1e5;

}  // namespace

void SceneReader::read_output(const Map& root) {
  OutputDef& out = s_.output;
  out.where = root.where_of("output");
  out.dir_where = root.value().where_of_child("output.dir");
  // SCENE.md is silent: 200 history rows over the run.
  out.history_interval = s_.end_time / 200;
  const auto v = root.find("output");
  if (!v) return;
  const Map m(*v, {"dir", "frames", "fields", "history_interval", "checkpoint_interval", "probes"});
  out.dir_where = m.where_of("dir");
  if (auto x = m.find("dir")) {
    out.dir = x->text();
    if (out.dir.empty()) x->fail("must not be empty");
  }
  if (auto x = m.find("frames")) out.frames = x->integer(0);
  if (auto x = m.find("fields")) {
    out.fields.clear();
    for (const Value& f : x->items()) {
      const std::string name = f.choice("field", kFields, kFieldsLater);
      if (std::find(out.fields.begin(), out.fields.end(), name) != out.fields.end())
        f.fail("listed twice");
      out.fields.push_back(name);
    }
  }
  if (auto x = m.find("history_interval")) {
    out.history_interval = x->positive();
    // A row is written per interval: a tiny interval is a run that never
    // ends (1e-300 spun in the row loop) and a file without bound.
    const double rows = s_.end_time / out.history_interval;
    if (!(rows <= kMaxHistoryRows))
      x->fail("gives " + number_text(rows) + " history rows over end_time " +
              number_text(s_.end_time) + " s, more than the limit of " +
              number_text(kMaxHistoryRows) + " rows: give a larger interval");
  }
  if (auto x = m.find("checkpoint_interval")) {
    out.checkpoint_interval = x->positive();
    // Each checkpoint writes the whole state (and fsyncs it): more than
    // kMaxCheckpoints is a run that does little else.
    const double count = s_.end_time / out.checkpoint_interval;
    if (!(count <= kMaxCheckpoints))
      x->fail("gives " + number_text(count) + " checkpoints over end_time " +
              number_text(s_.end_time) + " s, more than the limit of " +
              number_text(kMaxCheckpoints) + ": give a larger interval");
  }
  if (auto x = m.find("probes")) {
    for (const Value& item : x->items()) {
      const ProbeDef p = read_probe(item);
      for (std::size_t i = 0; i < out.probes.size(); ++i) {
        const ProbeDef& q = out.probes[i];
        if (q.quantity == p.quantity && q.body == p.body && q.nodes.group == p.nodes.group &&
            same_pair(q.pair_a, q.pair_b, p.pair_a, p.pair_b))
          item.fail("duplicate probe (also output.probes." + std::to_string(i) + ")");
      }
      out.probes.push_back(p);
    }
  }
}

ProbeDef SceneReader::read_probe(const Value& v) {
  const Map m(v, {"body", "pair", "nodes", "quantity"});
  ProbeDef p;
  p.where = v.where();
  const auto body = m.find("body");
  const auto pair = m.find("pair");
  const auto nodes = m.find("nodes");
  if ((body ? 1 : 0) + (pair ? 1 : 0) + (nodes ? 1 : 0) > 1)
    (nodes ? *nodes : *pair).fail("give one of body, pair and nodes");
  if (!body && !pair && !nodes)
    m.fail("give body: NAME, pair: [a, b] or nodes: {body: NAME, group: GROUP}");
  const Value quantity = m.get("quantity");
  if (nodes) {
    // The force (and a rod's moment) that the boundary conditions apply to
    // a node group; its columns are named after the group, so a box, which
    // has no name, is refused.
    const Map sel(*nodes, {"body", "group", "box"});
    if (auto box = sel.find("box"))
      box->fail("a reaction probe selects a node group (its columns are BODY.GROUP.fx ..): "
                "give group: NAME");
    const Value nb = sel.get("body");
    const BodyDef& b = body_named(nb);
    if (b.type != "deformable")
      nb.fail("'" + b.name + "' is " + (b.type == "rigid" ? "rigid" : "a surface") +
              "; reaction probes read node groups of deformable bodies");
    p.on_nodes = true;
    p.body = b.name;
    p.nodes.body = b.name;
    p.nodes.where = nodes->where();
    const Value group = sel.get("group");
    p.nodes.group = group.text();
    if (p.nodes.group.empty()) group.fail("must not be empty");
    if (!contains(kNodeQuantities, quantity.scalar()))
      quantity.fail(quantity.scalar() + " is not a node-group quantity (nodes: takes " +
                    yaml::join(kNodeQuantities) + "; body quantities take body: NAME)");
    p.quantity = quantity.scalar();
    return p;
  }
  if (contains(kNodeQuantities, quantity.scalar()))
    quantity.fail(quantity.scalar() +
                  " is a node-group quantity: give nodes: {body: NAME, group: GROUP}");
  if (body) {
    const BodyDef& b = body_named(*body);
    if (b.type == "surface")
      body->fail("'" + b.name + "' is a surface; probes read deformable and rigid bodies");
    p.body = b.name;
    if (contains(kPairQuantities, quantity.scalar()))
      quantity.fail(quantity.scalar() +
                    " is a contact quantity: give pair: [a, b] instead of body");
    p.quantity = quantity.choice("body quantity", kBodyQuantities);
    return p;
  }
  if (!pair->is_list() || pair->items().size() != 2)
    pair->fail("expected a pair [body, body], got " + pair->shown());
  p.pair_a = body_named(pair->items()[0]).name;
  p.pair_b = body_named(pair->items()[1]).name;
  std::vector<std::string> pairs;
  bool found = false;
  for (const ContactDef& c : s_.contacts) {
    found = found || same_pair(c.a, c.b, p.pair_a, p.pair_b);
    pairs.push_back("[" + c.a + ", " + c.b + "]");
  }
  if (!found)
    pair->fail("[" + p.pair_a + ", " + p.pair_b + "] is not a contact pair (" +
               (pairs.empty() ? "no contacts defined" : "contacts: " + yaml::join(pairs)) + ")");
  if (contains(kBodyQuantities, quantity.scalar()))
    quantity.fail(quantity.scalar() + " is a body quantity: give body: NAME instead of pair");
  p.quantity = quantity.choice("contact quantity", kPairQuantities);
  return p;
}

}  // namespace impact::scene_reader
