// SceneDef -> Model: what the user wrote (scene/) becomes what the engine
// runs (model/).
#pragma once

#include "geometry/analytic_surface.hpp"
#include "model/model.hpp"
#include "scene/scene_def.hpp"

namespace impact {

// Builds the model of a loaded scene. Throws SceneError for what can only be
// checked against the meshes (a box that selects no nodes, ...).
Model build_model(const SceneDef& def);

// The surface a loaded shape describes (shape.kind is one of the four).
AnalyticSurface make_surface(const ShapeDef& shape);

}  // namespace impact
