// Reads a study file (SCENE.md "Studies") into a StudyDef and checks it
// against its scene before anything runs. Every error is a SceneError
// "STUDY:LINE: KEY: what is wrong" (exit status 2, nothing written).
#pragma once

#include <string>

#include "study/study_def.hpp"

namespace impact {

// The file alone: unknown keys, types, empty lists, metric definitions,
// chart axes that are neither a varied parameter, a metric nor a study.csv
// column. `out_override` (--out) replaces `out:`; an empty one keeps it (or
// the default out/<study name> beside the study file).
StudyDef read_study(const std::string& path, const std::string& out_override = {});

// The study against its scene: the scene is loaded with the overrides of
// every run (a path the scene does not have, or a value it refuses, is an
// error at the `set:` or `vary:` key that gave it), and the model of the
// first run is built for its history columns (a metric on a column the
// scene will not write is an error at the metric's `column` key). Runs
// nothing, writes nothing.
void check_study(const StudyDef& study);

// read_study, then check_study.
StudyDef load_study(const std::string& path, const std::string& out_override = {});

}  // namespace impact
