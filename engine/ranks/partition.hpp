// The model's elements divided between N ranks (issue 17): METIS (Karypis &
// Kumar, "A fast and high quality multilevel scheme for partitioning
// irregular graphs", SIAM J. Sci. Comput. 20(1), 1998) on the element dual
// graph, each element weighted by its family's measured cost per cycle, and
// what the division costs each step (`impact check --ranks N` prints it).
//
// Elements are numbered globally as the model holds them: the solid batches
// in order, element by element, then the rod batches. Rigid bodies' meshes
// are not divided (every rank holds them: their motion is six numbers).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "model/model.hpp"

namespace impact {

struct RankShare {
  long elements = 0;
  double cost = 0;            // the weights' sum, us per cycle on one thread (the weights below)
  long nodes = 0;             // nodes its elements touch (owned and halo)
  long owned_nodes = 0;       // of those, the ones it owns (the lowest rank that holds a node)
  long shared_nodes = 0;      // of those, the ones another rank holds too
  long corners_received = 0;  // other ranks' element corners at its shared nodes, each step
};

struct Partition {
  int ranks = 1;
  std::vector<int> element_rank;  // per global element, its rank (-1: rigid, every rank)
  std::vector<RankShare> share;   // per rank
  long shared_nodes = 0;          // nodes held by more than one rank
  long cut_faces = 0;             // edges of the dual graph between ranks
  double imbalance = 1;           // the largest rank's cost over the mean
  // Bytes each step sends for the element forces: every rank that holds a
  // shared node receives the other ranks' corner contributions to it (two
  // 3-vectors a corner: the internal and the hourglass force, or a rod's
  // force and moment), so that each adds them in the global element order
  // of the one-process gather (bitwise the same sum).
  double bytes_per_step = 0;
};

// The family's cost per element-cycle in microseconds, one thread, from the
// benchmarks (tests/bench/README.md, "Element costs" and bench_step's
// rod_element): the dual graph's vertex weights.
double element_cost_us(ElementType type, int points);
inline constexpr double kRodElementCostUs = 0.50;

// Divides m's elements between `ranks` ranks (1 or more; at most the
// number of divisible elements). The same model and rank count give the
// same partition on every rank and every run (METIS with a fixed seed).
// Throws std::invalid_argument for a rank count the model cannot take.
Partition partition_model(const Model& m, int ranks);

// The lines `impact check --ranks N` prints.
std::string describe_partition(const Partition& p);

}  // namespace impact
