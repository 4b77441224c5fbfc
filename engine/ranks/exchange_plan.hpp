// What each rank sends and receives every step so that the nodal forces it
// gathers are the one-process forces, bit for bit (issue 17, "Parith/ON").
//
// A node's internal and hourglass forces are the sums of its elements'
// corner slots in the fixed node-to-corner order (Model::corner_of_node,
// elements/compute_internal_forces.cpp). A rank computes the corner slots
// of its own elements; for every node it holds that an element of another
// rank also touches, it receives that element's corner slot itself (not a
// partial sum), and then gathers exactly as one process does: the same
// terms in the same order, so the same bits. Every rank that holds a node
// computes the node's update from the same inputs, so halo nodes need no
// second exchange.
//
// Solid batches only: rods' node terms (RodBatch::node_terms) and the
// contact surfaces are not in the plan yet.
#pragma once

#include <cstdint>
#include <vector>

#include "model/model.hpp"
#include "ranks/partition.hpp"

namespace impact {

struct ExchangePlan {
  int rank = 0;
  std::vector<char> holds;      // per global node: 1 if an element of this rank touches it
  std::vector<int> held_nodes;  // those nodes, increasing
  // Per other rank q (index q; empty for q == rank): the corner slots (ids
  // into Model::corner_f_int / corner_f_hg) of q's elements at nodes this
  // rank holds, increasing; q's send_slots[rank] is the same list.
  std::vector<std::vector<std::uint32_t>> recv_slots;
  std::vector<std::vector<std::uint32_t>> send_slots;
  // Bytes received a step: two 3-vectors a slot.
  double bytes_received() const;
};

// What a rank exchanges with one other: the slots it sends and those it
// receives into (ids into the corner arrays of its model), in increasing
// global slot order, so that one side's send list and the other side's
// receive list name the same slots in the same order.
struct SlotLink {
  int rank = 0;
  std::vector<std::uint32_t> send, recv;
};
// The plan's links, one per rank it exchanges with (the whole model's slot ids).
std::vector<SlotLink> slot_links(const ExchangePlan& plan);

// The plan of one rank, from the partition of the same model: each rank
// computes its own (O(nodes + corners), no per-rank arrays).
ExchangePlan exchange_plan(const Model& m, const Partition& p, int rank);

}  // namespace impact
