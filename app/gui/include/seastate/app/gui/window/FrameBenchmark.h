// The frame benchmark of `seastate-gui --benchmark-frames`: whole frames, or rendering alone, run
// back to back and timed.
#pragma once

namespace seastate::app {

class FramePresenter;

/// Figures of a benchmark run (ms per frame, frames per second).
struct BenchmarkResult {
    double simulationMs = 0.0; ///< wind model and surface evaluation
    double vtkUpdateMs = 0.0;  ///< poly data, colouring and chart data
    double renderMs = 0.0;     ///< rendering the window (to completion)
    double fps = 0.0;          ///< whole frames per second
    int chartDraws = 0;        ///< times the charts were drawn into the overlay layer's texture
    double chartDrawMs = 0.0;  ///< mean time of one such drawing (part of renderMs)
};

/// Runs `frames` frames of the presenter's sea with the overlays as they are, in fixed 1/30 s
/// steps (or, with simulate = false, only re-renders what a frame changes), with its frame timer
/// stopped meanwhile, and measures them.
BenchmarkResult benchmarkFrames(FramePresenter& presenter, int frames, bool simulate);

} // namespace seastate::app
