// WEC-Sim's imported waves: `spectrumImport` (f, S, phase) and `elevationImport` (t, eta)
// (docs/interop.md).
#pragma once

#include <seastate/core/interop/ToolWaves.h>

#include <string>
#include <vector>

namespace seastate::core {

/// The spectrumImport rows: one per distinct frequency, sorted. WEC-Sim takes one direction for
/// all of them and sums eta = sum sqrt(2 S(w) dw) cos(w t - k Xt + phase) with S(w) = S_f / 2 pi,
/// dw its own central differences of w (one-sided at the ends) and Xt the distance along its
/// direction; SeaState's components that share a frequency are added into one at the origin
/// (their complex amplitudes a e^{-i phi}), so the record at (0, 0) is SeaState's exactly, and
/// S_f = pi A^2 / dw reproduces each amplitude A, phase = -arg.
struct WecSimRow {
    double frequencyHz = 0.0; ///< f (Hz)
    double density = 0.0;     ///< S_f (m^2/Hz)
    double phase = 0.0;       ///< (rad), [0, 2 pi)
};

/// Throws std::invalid_argument for fewer than two distinct frequencies (WEC-Sim's widths need
/// two).
std::vector<WecSimRow> wecSimSpectrum(const std::vector<ToolWave>& waves);

/// The spectrumImport file: "f S phase" lines, no header (WEC-Sim's importdata).
std::string wecSimSpectrumText(const std::vector<WecSimRow>& rows);

/// The elevationImport file: "t eta" lines at (0, 0) from 0 to `duration` (s) every `dt` (s).
/// Throws std::invalid_argument for dt not > 0, duration < dt, or more than 1e7 lines.
std::string wecSimElevationText(const std::vector<ToolWave>& waves, double duration, double dt);

} // namespace seastate::core
