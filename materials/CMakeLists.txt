# materials/: constitutive laws. Leaf library: Eigen only.
add_library(impact_materials STATIC
  material.cpp
  parameters.cpp
  sym_eigen.cpp
  elastic.cpp
  linear_elastic.cpp
  plasticity.cpp
  failure.cpp
  eos.cpp
  neo_hookean.cpp
  rubber.cpp)
target_include_directories(impact_materials PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(impact_materials PUBLIC Eigen3::Eigen PRIVATE impact_warnings)
# The eigen-solver's square roots as vector instructions (sym_eigen.cpp):
# errno is never read; the roots are the same IEEE ones. -Wno-psabi: the
# 32-byte vectors pass between inline functions of that file only. No
# precompiled header: GCC refuses one built with errno maths.
set_source_files_properties(sym_eigen.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-Wno-psabi"
  SKIP_PRECOMPILE_HEADERS ON)
set_source_files_properties(plasticity.cpp PROPERTIES COMPILE_OPTIONS -Wno-psabi)
