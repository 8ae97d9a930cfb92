// Command-line options shared by every command that builds a sea: wind, spectrum, spreading,
// discretisation, depth, gravity and seed, and their translation into core::SeaParams.
#pragma once

#include <seastate/core/SeaParams.h>

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

namespace seastate::app {

struct ModelOptions {
    double wind = 10.0;        ///< (m/s)
    double directionDeg = 0.0; ///< (deg)
    int directions = 16;
    std::string spectrum = core::toString(core::SeaParams{}.spectrum);
    double fetch = 100.0e3; ///< (m)
    std::string spreading = core::toString(core::SeaParams{}.spreading.model);
    double s = 10.0;
    double depth = 0.0;   ///< (m); 0 = not given = deep water
    double gravity = 9.8; ///< (m/s^2)
    std::uint64_t seed = 1;
    double wMin = -1.0, wMax = -1.0, dw = -1.0; ///< band override (rad/s); < 0 = not given
    std::string spectrumFile; ///< measured spectrum (NDBC or CSV); empty = the wind's spectrum
    std::string record;       ///< record time in spectrumFile; empty = its first record
    /// In-bin frequency sampling (a core::FrequencySampling name).
    std::string frequencies = core::toString(core::SeaParams{}.frequencies);

    /// Registers the spectrum options (--wind, --spectrum, --fetch, --gravity) on a command.
    void addSpectrumOptions(CLI::App& command);
    /// Registers every model option (spectrum ones plus direction, spreading, band, depth, seed).
    void addModelOptions(CLI::App& command);
    /// Checks every value and builds the sea. Throws UsageError naming the option and range.
    core::SeaParams toSeaParams() const;
    /// Checks and builds the spectrum parameters only. Throws UsageError.
    core::SpectrumParams toSpectrumParams() const;

private:
    CLI::App* m_command = nullptr;
};

/// Output formats a command may offer.
enum class Format { Table, Csv, Json };
/// Registers --format with the given choices (the first is the default).
void addFormatOption(CLI::App& command, std::string& value,
                     const std::vector<std::string>& choices);
Format parseFormat(const std::string& value);

} // namespace seastate::app
