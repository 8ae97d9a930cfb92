// VTK's own threads: the parallel loops (vtkSMPTools) inside VTK's filters and writers, which an
// export with one thread keeps on that thread.
#pragma once

namespace seastate::vis {

/// From now on VTK's parallel loops (vtkSMPTools: among them the range of every array VTK's XML
/// writer computes for each file) run on the thread that calls them, with no thread pool of their
/// own. Debian's VTK runs them on TBB, which starts a worker per further core on first use, so a
/// process meant to use one core (`seastate run --threads 1`, one MPI rank per core) calls this
/// before it writes anything. Process-wide and not thread-safe (vtkSMPTools::SetBackend): call it
/// while no other thread uses VTK. Does not throw.
void runVtkLoopsOnCallingThread();

} // namespace seastate::vis
