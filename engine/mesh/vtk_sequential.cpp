// VTK's SMP tools on their sequential backend, for the child process that
// reads a VTK file (read_vtk.cpp): it must not start TBB threads in a
// process forked from a threaded one. Compiled as C++17
// (engine/mesh/CMakeLists.txt): vtkSMPTools.h does not compile under
// C++20 with GCC 12 (shared/DEPENDENCIES.md).
#include <vtkSMPTools.h>

namespace impact::readers {

void use_sequential_vtk() { vtkSMPTools::SetBackend("Sequential"); }

}  // namespace impact::readers
