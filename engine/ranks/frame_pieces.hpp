// A rank's pieces of a frame (issue 17): per body, the cells of its own
// elements and the points they use, with the fields of output.fields,
// written to frames/BODY_NNNNNN_RRRR.vtu; rank 0's writer joins them in
// frames/BODY_NNNNNN.pvtu (OutputWriter::write_pieces), which the .pvd
// lists. A point shared by ranks is in each of their pieces, with the same
// values (every rank that holds a node computes it alike). A rigid body is
// rank 0's piece alone (every rank holds it); the others' pieces of it are
// empty.
#pragma once

#include <string>
#include <vector>

#include "output/write_outputs.hpp"
#include "ranks/local_model.hpp"

namespace impact {

// Writes this rank's pieces of frame `index` (of its local model, at the
// view's time) into DIR/frames. Throws OutputError.
void write_frame_pieces(const LocalModel& lm, const StepView& view, const std::string& dir,
                        int index);

}  // namespace impact
