// Colours for the coupled contacts' Gauss-Seidel sweeps (DESIGN.md "Contact":
// "Gauss-Seidel sweeps (coloured for TBB)"): greedy in contact order, each
// contact takes the smallest colour that no earlier contact sharing one of
// its resources (a deformable node, a free rigid body) has. A sweep runs the
// colours in turn and a colour's contacts in parallel: they touch disjoint
// velocities, so the result is the same for any thread count, and the order
// of the sweep is the colour order.
//
// The buffers keep their capacity from one step to the next: once the
// contact set has reached its size, colouring allocates nothing. The colours
// a resource has given out are a bitset of 64-colour words, chained per
// resource in one pool (a rigid body that every contact touches gives out as
// many colours as it has contacts; a node, a few).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace impact {

class ContactColouring {
 public:
  // Capacity for `resources` resources, `contacts` contacts and `takes`
  // (resource, contact) pairs in all, so that colourings within these sizes
  // allocate nothing.
  void reserve(std::size_t resources, std::size_t contacts, std::size_t takes);
  // Starts a colouring of `contacts` contacts over resources 0 .. resources-1.
  void begin(int resources, int contacts);
  // Colours contact k (k increasing from one call to the next), which touches
  // `resources` (distinct ids, at most 1 + kMaxMasters: a slave and its
  // masters); returns its colour.
  int add(int k, std::span<const int> resources);
  // Groups the coloured contacts by colour, in contact order within a colour
  // (contacts never added are in no colour).
  void finish();

  int colours() const { return colours_; }
  // The contacts of colour c, after finish().
  std::span<const int> colour(int c) const {
    return std::span<const int>(by_colour_)
        .subspan(colour_start_[c], colour_start_[c + 1] - colour_start_[c]);
  }

 private:
  struct Word {
    std::uint64_t used = 0;  // bit b: colour 64 word + b is taken
    int word = 0;
    int next = -1;  // the resource's next word (higher), -1 none
  };
  void take(int resource, int colour);

  int colours_ = 0;
  std::vector<int> head_;  // per resource: its lowest word in pool_, -1 none
  std::vector<Word> pool_;
  std::vector<int> colour_of_;     // per contact, -1 not coloured
  std::vector<int> colour_start_;  // colour c: by_colour_[colour_start_[c] .. [c + 1])
  std::vector<int> by_colour_;
  std::vector<int> fill_;
};

}  // namespace impact
