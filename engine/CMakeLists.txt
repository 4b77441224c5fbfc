# engine/: one folder (and one static library) per concept; includes point
# one way (README.md draws the order): cli -> study -> {run, setup}; run -> step ->
# {elements, contact, output} -> model -> {geometry, mesh, scene}; setup ->
# {elements, mesh, model}; cli -> ranks -> model. materials/ and broadphase/
# are leaves.
# Headers are included by their folder: #include "model/model.hpp".
set(IMPACT_ENGINE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
foreach(dir scene geometry mesh model ranks elements contact output step run setup study cli)
  add_subdirectory(${dir})
endforeach()

# Everything a program built on the engine links (tests, benchmarks, demos).
add_library(impact_engine INTERFACE)
target_link_libraries(impact_engine INTERFACE impact_cli)
