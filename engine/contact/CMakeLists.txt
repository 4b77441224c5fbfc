# contact/: detection (analytic surfaces, body pairs), mortar weights, the
# local laws, the colours and the Gauss-Seidel solve, the penalty baseline.
add_library(impact_contact STATIC
  contact_geometry.cpp mortar.cpp body_contact.cpp detect_contacts.cpp
  contact_laws.cpp contact_colouring.cpp rigid_view.cpp solve_contacts.cpp penalty_contacts.cpp
  rod_contact.cpp)
target_link_libraries(impact_contact PUBLIC impact_model impact_broadphase TBB::tbb
  PRIVATE impact_warnings)
