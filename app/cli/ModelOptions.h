// Command-line options shared by every command that builds a sea: wind, spectrum, spreading,
// discretisation, depth, gravity and seed, and their translation into core::SeaParams.
#pragma once

#include <seastate/core/SeaParams.h>
#include <seastate/core/SpectrumText.h>

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace seastate::app {

struct ModelOptions {
    /// The sea the options describe: the numeric options are read straight into it (the wind
    /// direction and the band override are translated by toSeaParams).
    core::SeaParams sea;
    double directionDeg = 0.0; ///< (deg)
    /// Model names, from core's name tables.
    std::string spectrum = core::toString(sea.spectrum);
    std::string spreading = core::toString(sea.spreading.model);
    std::string frequencies = core::toString(sea.frequencies);
    std::string estimator = core::toString(sea.directionEstimator);
    std::string edges = core::toString(core::BinEdges::Midpoint);
    double wMin = -1.0, wMax = -1.0, dw = -1.0; ///< band override (rad/s); < 0 = not given
    std::string spectrumFile; ///< measured spectrum (NDBC or CSV); empty = the wind's spectrum
    std::string record;       ///< record time in spectrumFile; empty = its first record

    /// Registers the spectrum options (--wind, --spectrum, --fetch, --gravity) on a command.
    void addSpectrumOptions(CLI::App& command);
    /// Registers every model option (spectrum ones plus direction, spreading, band, depth, seed).
    void addModelOptions(CLI::App& command);
    /// Checks every value and builds the sea. Throws UsageError naming the option and range.
    core::SeaParams toSeaParams() const;
    /// Checks the spectrum options only and gives the sea they describe (the other fields keep
    /// their defaults). Throws UsageError.
    core::SeaParams toSpectrumSea() const;
    /// toSpectrumSea()'s spectrum parameters. Throws UsageError.
    core::SpectrumParams toSpectrumParams() const { return toSpectrumSea().spectrumParams(); }

private:
    CLI::App* m_command = nullptr;
};

/// Output formats a command may offer.
enum class Format { Table, Csv, Json };

/// Registers --format offering `offered` (the first is the default), as names.
void addFormatOption(CLI::App& command, std::string& value, const std::vector<Format>& offered);
/// The format a --format value names (one addFormatOption checked).
Format parseFormat(const std::string& value);

} // namespace seastate::app

template <>
struct seastate::core::NameTable<seastate::app::Format> {
    using Format = seastate::app::Format;
    static constexpr const char* kWhat = "format";
    static constexpr std::array<NamedValue<Format>, 3> kTable{{
        {Format::Table, "table", "aligned table"},
        {Format::Csv, "csv", "CSV"},
        {Format::Json, "json", "JSON"},
    }};
};
