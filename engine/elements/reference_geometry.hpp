// The element batches' reference geometry and lumped masses.
#pragma once

#include "model/model.hpp"

namespace impact {

// (Re)computes every batch's reference geometry (uniform gradients, volumes,
// lumped masses) from info.X and resets x = X, stresses and hourglass state.
// build_model calls it; tests call it after moving reference nodes.
void init_reference(Model& m);

}  // namespace impact
