// The child process that reads a VTK file (read_vtk.cpp): VTK's SMP tools
// on their sequential backend (it must not start TBB threads in a process
// forked from a threaded one), and VTK's logger silent on stderr (what VTK
// reports reaches read_vtk through its observers, and becomes our message).
// Compiled as C++17 (engine/mesh/CMakeLists.txt): vtkSMPTools.h does not
// compile under C++20 with GCC 12 (shared/DEPENDENCIES.md).
#include <vtkLogger.h>
#include <vtkSMPTools.h>

namespace impact::readers {

void prepare_vtk_child() {
  vtkSMPTools::SetBackend("Sequential");
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
}

}  // namespace impact::readers
