# Verification against closed-form and published numbers (REFERENCES.md),
# at CI-sized meshes.
impact_add_test(test_bar_impact test_bar_impact.cpp impact_engine)
impact_add_test(test_coulomb test_coulomb.cpp impact_engine)
impact_add_test(test_axisymmetric_bar test_axisymmetric_bar.cpp impact_engine)
impact_add_test(test_body_contact test_body_contact.cpp impact_engine)
# The fully integrated 3D Taylor bar (hex8_full, ~7 core-minutes) is an entry
# of its own, labelled `long` as well (below): `ctest -LE long` is the
# developer loop, CI runs everything.
impact_add_test(test_taylor_bar test_taylor_bar.cpp impact_engine
  FILTER -TaylorBar.ThreeDFullyIntegrated)
target_compile_definitions(test_taylor_bar PRIVATE IMPACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
impact_add_test_cases(test_taylor_bar_full test_taylor_bar TaylorBar.ThreeDFullyIntegrated)

impact_add_test(test_penalty test_penalty.cpp impact_engine)
target_compile_definitions(test_penalty PRIVATE IMPACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
impact_add_test(test_self_contact test_self_contact.cpp impact_engine)
impact_add_test(test_hertz test_hertz.cpp impact_engine)
target_sources(test_hertz PRIVATE finite_ball.cpp)
impact_add_test(test_contact_patch test_contact_patch.cpp impact_engine)
impact_add_test(test_rigid_body test_rigid_body.cpp impact_engine)
impact_add_test(test_shock test_shock.cpp impact_engine)
impact_add_test(test_rods test_rods.cpp impact_engine)
impact_add_test(test_rod_contact_solids test_rod_contact_solids.cpp impact_engine)
target_compile_definitions(test_rods PRIVATE IMPACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_definitions(test_shock PRIVATE IMPACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Verification runs whole scenes: too slow for the sanitizer build, which
# runs the unit tests (ctest -LE verification).
get_property(verification_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${verification_tests} PROPERTIES LABELS verification)
set_tests_properties(test_taylor_bar_full PROPERTIES LABELS "verification;long")
# The longest first (ctest -j starts by COST; a clean clone has no timings
# of its own): test_taylor_bar_full took 108 s and started 58th of 65, the
# last 100 s of the run on one core (CI of 2026-12-21).
set_tests_properties(test_taylor_bar_full PROPERTIES COST 1000)
set_tests_properties(test_hertz PROPERTIES COST 500)
set_tests_properties(test_taylor_bar PROPERTIES COST 300)
