# study/: `impact study` (SCENE.md "Studies"): the study file, its runs as
# `impact run` child processes, study.csv, the charts, study.md.
add_library(impact_study STATIC study_def.cpp load_study.cpp measures.cpp spawn_process.cpp
  run_study.cpp study_report.cpp)
target_include_directories(impact_study PUBLIC ${IMPACT_ENGINE_DIR})
# The study file is read with the scene reader's helpers (scene/yaml_reader.hpp,
# yaml-cpp); history_columns() (output/) and build_model() (setup/) say
# which columns a scene writes.
target_link_libraries(impact_study PUBLIC impact_scene impact_run impact_setup
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json impact_warnings)

# The charts are drawn by demos/plot_study.py, carried inside the binary (as
# `impact run --plot` carries demos/plot_history.py).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/demos/plot_study.py)
file(READ ${PROJECT_SOURCE_DIR}/demos/plot_study.py IMPACT_PLOT_STUDY_SCRIPT)
configure_file(plot_study_script.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/plot_study_script.hpp @ONLY)
target_include_directories(impact_study PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
