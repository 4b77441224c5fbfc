# scene/: YAML in, SceneDef out (yaml-cpp only here).
add_library(impact_scene STATIC scene_def.cpp yaml_reader.cpp scene_loader.cpp
  load_materials.cpp load_bodies.cpp load_surfaces.cpp load_contacts.cpp load_motion.cpp
  load_output.cpp)
target_include_directories(impact_scene PUBLIC ${IMPACT_ENGINE_DIR})
target_link_libraries(impact_scene PUBLIC Eigen3::Eigen PRIVATE yaml-cpp impact_warnings)
