# contact/: detection (analytic surfaces, body pairs), mortar weights, the solve.
add_library(impact_contact STATIC
  contact_geometry.cpp mortar.cpp body_contact.cpp detect_contacts.cpp solve_contacts.cpp)
target_link_libraries(impact_contact PUBLIC impact_model impact_broadphase TBB::tbb
  PRIVATE impact_warnings)
