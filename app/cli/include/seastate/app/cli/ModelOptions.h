// Command-line options shared by every command that builds a sea: wind, spectrum, spreading,
// discretisation, depth, gravity and seed, and their translation into core::SeaParams.
#pragma once

#include <seastate/core/measured/SpectrumText.h>
#include <seastate/core/spectra/SeaParams.h>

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

    /// Registers the options S(w) depends on (--wind, --spectrum, --fetch, --gravity, --depth for
    /// tma, --spectrum-file with --record and --bin-edges) on a command.
    void addSpectrumOptions(CLI::App& command);
    /// Registers every model option (the spectrum ones plus direction, spreading, band, seed,
    /// frequencies, direction estimator).
    void addModelOptions(CLI::App& command);
    /// Checks every value and builds the sea. Throws UsageError naming the option and range.
    core::SeaParams toSeaParams() const;
    /// Checks the spectrum options only and gives the sea they describe, with its measured record
    /// when --spectrum-file is given (the other fields keep their defaults). Throws UsageError.
    core::SeaParams toSpectrumSea() const;
    /// toSpectrumSea()'s spectrum parameters. Throws UsageError.
    core::SpectrumParams toSpectrumParams() const { return toSpectrumSea().spectrumParams(); }
    /// Throws UsageError "--wind cannot be combined with --scenario ..." when any of the
    /// registered options was given: a scenario file sets the sea itself.
    void refuseWithScenario() const;

private:
    CLI::App* m_command = nullptr;
    std::vector<std::string> m_names; ///< the options registered, in order
};

/// Adds the plain-decimal check to every numeric option of `app` and its subcommands (CLI11 would
/// also take 0x1F, 0b101, 1'000, inf, and wrap a sign for unsigned options; -0 reads as 0), and
/// a non-empty check to every text option: the one reader of typed numbers of the command line
/// and of the Python module. Messages: "'0x1F' is not a decimal number", "... is out of range".
void requireDecimalNumbers(CLI::App& app);

/// Output formats a command may offer.
enum class Format { Table, Csv, Json };

/// Registers --format offering `offered` (the first is the default), as names.
void addFormatOption(CLI::App& command, std::string& value, const std::vector<Format>& offered);
/// The format a --format value names (one addFormatOption checked).
Format parseFormat(const std::string& value);
/// Registers --precision N: significant digits of the numbers in tables, CSV and text, in
/// core::limits::kPrecision (default kDefaultPrecision); JSON numbers stay exact.
void addPrecisionOption(CLI::App& command, int& digits);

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
