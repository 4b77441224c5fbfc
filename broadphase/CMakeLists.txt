# broadphase/: FCL-backed contact candidate search. Leaf library: FCL, Eigen
# and TBB (the refit's parallel loops) only, nothing from engine/. FCL is PRIVATE: no public header includes it.
add_library(impact_broadphase STATIC
  surface.cpp
  boundary_extraction.cpp
  self_contact_filter.cpp
  facet_tree.cpp
  candidate_search.cpp
  segment_search.cpp
  brute_force_search.cpp)
target_include_directories(impact_broadphase PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(impact_broadphase PUBLIC Eigen3::Eigen PRIVATE fcl TBB::tbb impact_warnings)
