// One MPI rank's share of a model (issue 17): its elements and the nodes
// they touch, numbered locally in the whole model's order, with what it
// exchanges with the other ranks each step and the nodes whose energy
// terms it adds (owned). Built on every rank from the whole model and its partition (so
// the whole model is built once on every rank at the start; rank 0 keeps
// it to write the outputs from).
//
// The local model runs the unchanged step (run/simulation.cpp) on local
// ids:
// - the elements of each batch in increasing global order, every batch
//   kept (some empty), so batch ids are the whole model's;
// - the nodes held (touched by an element of the rank; a rigid body's and
//   those of no element are held by every rank) in increasing global
//   order, so each body's nodes stay one range;
// - the corner slots: its own elements', then those it receives appended,
//   and each node's list in the whole model's order (increasing global
//   slot id), so that its gather adds the same terms in the same order
//   as one process: the same bits (ranks/README.md).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "model/model.hpp"
#include "ranks/exchange_plan.hpp"
#include "ranks/partition.hpp"

namespace impact {

struct LocalModel {
  Model model;
  int rank = 0, ranks = 1;
  std::vector<int> global_node;  // per local node, its id in the whole model (increasing)
  std::vector<char> owned;       // per local node: this rank owns it (adds its energy terms)
  // Per local node: held (its forces whole: an element of the rank touches
  // it, or it is on a contact surface every rank holds), or a placeholder
  // (a node of a body in body contact kept for its ids, never updated).
  std::vector<char> held;
  // Per batch, per local element: its index in the whole model's batch.
  std::vector<std::vector<int>> global_element;
  // Per body: its first node and its node count in the whole model.
  std::vector<int> body_first, body_count;
  // The corner slots exchanged each step with each neighbour rank (local
  // ids): its own elements' sent, the appended ones received into.
  std::vector<SlotLink> neighbours;
  double initial_energy = 0;  // E_0 of the whole model, in the one-process order
};

// Why `m` cannot run divided between ranks yet (what the first version of
// issue 17 leaves out), or empty when it can.
std::string ranks_unsupported(const Model& m);

// Rank `rank`'s share of `whole` divided by `p`.
LocalModel make_local_model(const Model& whole, const Partition& p, int rank);

// Rank 0's whole model as its outputs read it on MPI ranks (history rows
// from the probes' reduced sums, frames in pieces from the rank's own
// model, summary.json): its definition, bodies, probes, contacts,
// connectivity and positions; the nodes' and elements' other arrays freed
// (about 1.4 kB an element of a hex8 j2 box).
void keep_for_outputs(Model& whole);

}  // namespace impact
