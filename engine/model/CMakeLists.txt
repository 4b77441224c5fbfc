# model/: the Model the engine runs and the types the stages share.
add_library(impact_model STATIC model.cpp checkpoint_io.cpp)
target_link_libraries(impact_model
  PUBLIC impact_scene impact_mesh impact_geometry impact_materials impact_broadphase Eigen3::Eigen TBB::tbb
  PRIVATE impact_warnings)
