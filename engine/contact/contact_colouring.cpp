#include "contact/contact_colouring.hpp"

#include <algorithm>
#include <bit>

#include "model/step_types.hpp"

namespace impact {

// A take adds at most one word to the pool; there are at most `contacts`
// colours.
void ContactColouring::reserve(std::size_t resources, std::size_t contacts, std::size_t takes) {
  head_.reserve(resources);
  pool_.reserve(takes);
  colour_of_.reserve(contacts);
  colour_start_.reserve(contacts + 1);
  by_colour_.reserve(contacts);
  fill_.reserve(contacts);
}

void ContactColouring::begin(int resources, int contacts) {
  colours_ = 0;
  head_.assign(resources, -1);
  pool_.clear();
  colour_of_.assign(contacts, -1);
}

// Marks `colour` taken at `resource`: its word, inserted in the resource's
// chain (ascending) if new.
void ContactColouring::take(int resource, int colour) {
  const int word = colour / 64;
  int prev = -1, at = head_[resource];
  while (at >= 0 && pool_[at].word < word) {
    prev = at;
    at = pool_[at].next;
  }
  if (at < 0 || pool_[at].word != word) {
    const int fresh = static_cast<int>(pool_.size());
    pool_.push_back({0, word, at});
    (prev < 0 ? head_[resource] : pool_[prev].next) = fresh;
    at = fresh;
  }
  pool_[at].used |= std::uint64_t{1} << (colour % 64);
}

// The smallest colour free at every resource: word by word, the union of
// the resources' taken bits, until a word has a free bit.
int ContactColouring::add(int k, std::span<const int> resources) {
  int cursor[1 + kMaxMasters];  // per resource: its chain at the current word
  const int nres = static_cast<int>(resources.size());
  for (int i = 0; i < nres; ++i) cursor[i] = head_[resources[i]];
  int colour = -1;
  for (int word = 0; colour < 0; ++word) {
    std::uint64_t taken = 0;
    for (int i = 0; i < nres; ++i) {
      while (cursor[i] >= 0 && pool_[cursor[i]].word < word) cursor[i] = pool_[cursor[i]].next;
      if (cursor[i] >= 0 && pool_[cursor[i]].word == word) taken |= pool_[cursor[i]].used;
    }
    if (~taken != 0) colour = 64 * word + std::countr_one(taken);
  }
  for (int i = 0; i < nres; ++i) take(resources[i], colour);
  colour_of_[k] = colour;
  colours_ = std::max(colours_, colour + 1);
  return colour;
}

void ContactColouring::finish() {
  colour_start_.assign(colours_ + 1, 0);
  for (const int c : colour_of_)
    if (c >= 0) ++colour_start_[c + 1];
  for (int c = 0; c < colours_; ++c) colour_start_[c + 1] += colour_start_[c];
  by_colour_.resize(colour_start_[colours_]);
  fill_.assign(colour_start_.begin(), colour_start_.end() - 1);
  for (std::size_t k = 0; k < colour_of_.size(); ++k)
    if (colour_of_[k] >= 0) by_colour_[fill_[colour_of_[k]]++] = static_cast<int>(k);
}

}  // namespace impact
