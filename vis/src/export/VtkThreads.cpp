// VTK's parallel loops kept on the calling thread (vtkSMPTools' sequential backend).
#include <seastate/vis/export/VtkThreads.h>

#include <vtkSMPTools.h>

namespace seastate::vis {

void runVtkLoopsOnCallingThread() {
    // Every VTK build has the sequential backend, so this cannot fail.
    vtkSMPTools::SetBackend("Sequential");
}

} // namespace seastate::vis
