// A scenario run (SeaRun) as the frame source of vis::ParallelExport, so that `seastate run` and
// the GUI's export write the same frames.
#pragma once

#include <seastate/app/run/SeaRun.h>
#include <seastate/vis/export/ParallelExport.h>

#include <utility>

namespace seastate::app {

/// Fills export frames from a SeaRun, on the thread that produces them. Keeps a reference to
/// `sea`, which must outlive it.
class SeaRunSource {
public:
    explicit SeaRunSource(SeaRun& sea) : m_sea(sea) {}

    /// Frame `index` of the run into `frame`. Throws what SeaRun::frame throws.
    void operator()(long long index, vis::ExportFrame& frame) {
        m_sea.frame(index, frame.surface, m_data);
        // Swapped, not copied: the frame's old buffers come back to be refilled, so a run reuses
        // the same few buffers for every frame.
        std::swap(frame.info, m_data.info);
        frame.components.swap(m_data.components);
        frame.spectrum.swap(m_data.spectrum);
    }

private:
    SeaRun& m_sea;
    FrameData m_data;
};

} // namespace seastate::app
