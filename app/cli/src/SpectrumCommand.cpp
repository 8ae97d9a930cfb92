// `seastate spectrum`: S(w) of a wind over a frequency range.
#include <seastate/app/cli/Commands.h>
#include <seastate/app/cli/JsonText.h>
#include <seastate/app/cli/ModelOptions.h>
#include <seastate/app/cli/TextOutput.h>
#include <seastate/app/cli/UsageError.h>
#include <seastate/core/common/Limits.h>
#include <seastate/core/measured/MeasuredSpectrum.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/Diagnostics.h>
#include <seastate/core/spectra/Spectrum.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <utility>

namespace seastate::app {
namespace {

struct SpectrumOptions {
    ModelOptions model;
    std::optional<double> from; ///< (rad/s); none = the simulated band's lower edge
    std::optional<double> to;   ///< (rad/s); none = the simulated band's upper edge
    long long samples = 200;
    std::string format;
    int digits = core::limits::kDefaultPrecision;
};

/// The columns of the table and CSV, and the JSON arrays' keys.
const std::vector<Column> kColumns{{"w", "rad/s"}, {"S", "m^2 s/rad"}};
/// The units of the JSON document's numbers.
const std::vector<Column> kUnits{{"wind_speed", "m/s"}, {"gravity", "m/s^2"}, {"fetch", "m"},
                                 {"depth", "m"},        {"w_peak", "rad/s"},  {"hs_full", "m"},
                                 {"w_min", "rad/s"},    {"w_max", "rad/s"},   {"dw", "rad/s"},
                                 {"w", "rad/s"},        {"S", "m^2 s/rad"}};

constexpr long long kMaxSamples = 10'000'000;

void run(const SpectrumOptions& o) {
    const core::SeaParams sea = o.model.toSpectrumSea();
    const core::SpectrumParams params = sea.spectrumParams();
    const auto spectrum = core::makeSpectrum(params);
    // The band and class as `summary` shows them (a measured record's: its bins, no class).
    const core::ComponentSet set = core::buildComponents(sea);
    const core::FrequencyBand band = set.band;
    const bool measured = params.model == core::SpectrumModel::Measured;
    const double from = o.from.value_or(band.wMin);
    const double to = o.to.value_or(band.wMax);
    if (!(from >= 0.0) || !std::isfinite(to) || !(from < to)) {
        throw UsageError("--from must be >= 0 and below --to, both finite (got " +
                         formatNumber(from) + " and " + formatNumber(to) + " rad/s)");
    }
    if (o.samples < 2 || o.samples > kMaxSamples) {
        throw UsageError("--samples must be in [2, " + std::to_string(kMaxSamples) + "] (got " +
                         std::to_string(o.samples) + ")");
    }
    std::vector<double> w(static_cast<std::size_t>(o.samples));
    std::vector<double> s(w.size());
    for (std::size_t i = 0; i < w.size(); ++i) {
        // The last sample is `to` exactly, not a rounded from + (to - from).
        w[i] = i + 1 == w.size() ? to
                                 : from + (to - from) * static_cast<double>(i) /
                                              static_cast<double>(w.size() - 1);
        s[i] = spectrum->density(w[i]);
        if (!std::isfinite(s[i])) { // checked before a byte of the streamed output is written
            throw std::runtime_error("the spectrum is not finite at w = " + formatNumber(w[i]) +
                                     " rad/s; nothing was written");
        }
    }
    if (parseFormat(o.format) == Format::Json) {
        // Streamed like the CSV: a document held whole would take many times its text.
        StdoutWriter stream;
        std::string& out = stream.text();
        JsonFields fields(out);
        fields.text("spectrum", spectrum->name());
        if (measured) {
            fields.text("source", params.measured->source);
            fields.text("record", params.measured->time);
        } else {
            fields.number("wind_speed", params.windSpeed);
        }
        fields.number("gravity", params.gravity);
        if (params.model == core::SpectrumModel::Jonswap ||
            params.model == core::SpectrumModel::Tma) {
            fields.number("fetch", params.fetch);
        }
        if (params.model == core::SpectrumModel::Tma) {
            fields.number("depth", params.depth);
        }
        fields.numberOrNull("w_peak", spectrum->peakFrequency()); // null for a calm sea
        fields.number("hs_full", core::significantHeight(spectrum->moment(0)));
        if (!measured) {
            fields.integer("class", set.seaStateClass);
        }
        fields.open("band");
        appendBandJson(out, band);
        fields.open("units");
        appendJsonUnits(out, kUnits);
        for (const auto& [key, values] :
             {std::pair<const char*, const std::vector<double>*>{"w", &w}, {"S", &s}}) {
            fields.open(key);
            out += '[';
            for (std::size_t i = 0; i < values->size(); ++i) {
                out += i == 0 ? "" : ", ";
                appendJsonNumber(out, (*values)[i]);
                stream.flushIfFull();
            }
            out += ']';
        }
        out += "\n}\n";
        stream.flush();
        return;
    }
    // Rows are streamed (up to 1e7 of them): a table held whole would take over 2 GB. The aligned
    // table's widths come from a first pass over the formatted numbers.
    const bool csv = parseFormat(o.format) == Format::Csv;
    const auto fmt = [&o](double value) { return formatNumber(value, o.digits); };
    std::size_t widthW = headerCell(kColumns[0]).size();
    std::size_t widthS = headerCell(kColumns[1]).size();
    for (std::size_t i = 0; i < w.size() && !csv; ++i) {
        widthW = std::max(widthW, fmt(w[i]).size());
        widthS = std::max(widthS, fmt(s[i]).size());
    }
    const auto cell = [](const std::string& text, std::size_t width) {
        return std::string(width - std::min(width, text.size()), ' ') + text;
    };
    StdoutWriter stream;
    stream.text() += csv ? headerLine(kColumns) + "\n"
                         : cell(headerCell(kColumns[0]), widthW) + "  " +
                               cell(headerCell(kColumns[1]), widthS) + "\n";
    for (std::size_t i = 0; i < w.size(); ++i) {
        stream.text() += csv ? fmt(w[i]) + "," + fmt(s[i])
                             : cell(fmt(w[i]), widthW) + "  " + cell(fmt(s[i]), widthS);
        stream.text() += '\n';
        stream.flushIfFull();
    }
    stream.flush();
}

} // namespace

void addSpectrumCommand(CLI::App& app) {
    auto options = std::make_shared<SpectrumOptions>();
    CLI::App* command = app.add_subcommand(
        "spectrum", "Tabulate the frequency spectrum S(w) (m^2 s/rad) of a wind or of a measured "
                    "record (--spectrum-file)");
    options->model.addSpectrumOptions(*command);
    command->add_option("--from", options->from,
                        "First frequency (rad/s); default: the class band's w_min");
    command->add_option("--to", options->to,
                        "Last frequency (rad/s); default: the class band's w_max");
    command->add_option("--samples", options->samples, "Number of frequencies, 2 to 1e7")
        ->capture_default_str();
    addFormatOption(*command, options->format, {Format::Table, Format::Csv, Format::Json});
    addPrecisionOption(*command, options->digits);
    command->callback([options] { run(*options); });
}

} // namespace seastate::app
