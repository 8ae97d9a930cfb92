// Deterministic phase source.
#include <seastate/core/common/Angles.h>
#include <seastate/core/spectra/WaveComponent.h>

namespace seastate::core {

double PhaseSource::nextUnit() {
    // Top 53 bits of the 64-bit output give a double in [0, 1) exactly, on every platform.
    const std::uint64_t raw = m_engine();
    return static_cast<double>(raw >> 11U) * 0x1.0p-53;
}

double PhaseSource::next() {
    const double phase = nextUnit() * kTwoPi;
    return phase < kTwoPi ? phase : 0.0; // rounding may reach 2 pi, which is 0
}

} // namespace seastate::core
