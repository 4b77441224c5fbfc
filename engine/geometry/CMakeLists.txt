# geometry/: analytic surfaces and facet area vectors (Eigen only).
add_library(impact_geometry STATIC analytic_surface.cpp motion_law.cpp)
target_include_directories(impact_geometry PUBLIC ${IMPACT_ENGINE_DIR})
target_link_libraries(impact_geometry PUBLIC Eigen3::Eigen PRIVATE impact_warnings)
