// `seastate spectrum`: S(w) of a wind over a frequency range.
#include "Commands.h"
#include "JsonText.h"
#include "ModelOptions.h"
#include "TextOutput.h"
#include "UsageError.h"

#include <seastate/core/Diagnostics.h>
#include <seastate/core/SeaStateTable.h>
#include <seastate/core/Spectrum.h>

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
};

constexpr long long kMaxSamples = 10'000'000;

void run(const SpectrumOptions& o) {
    const core::SeaParams sea = o.model.toSpectrumSea();
    const core::SpectrumParams params = sea.spectrumParams();
    const auto spectrum = core::makeSpectrum(params);
    const core::SeaStateClass& seaClass = core::SeaStateTable::builtin().lookup(params.windSpeed);
    const core::FrequencyBand band = core::simulatedBand(sea);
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
        bool firstField = true;
        const auto field = [&](const char* key) {
            out += firstField ? "{\n  " : ",\n  ";
            firstField = false;
            appendJsonKey(out, key);
        };
        field("spectrum");
        appendJsonString(out, spectrum->name());
        field("wind_speed");
        appendJsonNumber(out, params.windSpeed);
        field("gravity");
        appendJsonNumber(out, params.gravity);
        if (params.model == core::SpectrumModel::Jonswap) {
            field("fetch");
            appendJsonNumber(out, params.fetch);
        }
        field("w_peak");
        appendJsonNumberOrInfinity(out, spectrum->peakFrequency()); // +inf for a calm sea
        field("hs_full");
        appendJsonNumber(out, core::significantHeight(spectrum->moment(0)));
        field("class");
        appendJsonInteger(out, seaClass.number);
        field("band");
        appendBandJson(out, band);
        for (const auto& [key, values] :
             {std::pair<const char*, const std::vector<double>*>{"w", &w}, {"S", &s}}) {
            field(key);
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
    std::size_t widthW = 1;
    std::size_t widthS = 1;
    for (std::size_t i = 0; i < w.size() && !csv; ++i) {
        widthW = std::max(widthW, formatNumber(w[i]).size());
        widthS = std::max(widthS, formatNumber(s[i]).size());
    }
    const auto cell = [](const std::string& text, std::size_t width) {
        return std::string(width - std::min(width, text.size()), ' ') + text;
    };
    StdoutWriter stream;
    stream.text() += csv ? "w,S\n" : cell("w", widthW) + "  " + cell("S", widthS) + "\n";
    for (std::size_t i = 0; i < w.size(); ++i) {
        stream.text() +=
            csv ? formatNumber(w[i]) + "," + formatNumber(s[i])
                : cell(formatNumber(w[i]), widthW) + "  " + cell(formatNumber(s[i]), widthS);
        stream.text() += '\n';
        stream.flushIfFull();
    }
    stream.flush();
}

} // namespace

void addSpectrumCommand(CLI::App& app) {
    auto options = std::make_shared<SpectrumOptions>();
    CLI::App* command = app.add_subcommand(
        "spectrum", "Tabulate the frequency spectrum S(w) (m^2 s/rad) of a wind");
    options->model.addSpectrumOptions(*command);
    command->add_option("--from", options->from,
                        "First frequency (rad/s); default: the class band's w_min");
    command->add_option("--to", options->to,
                        "Last frequency (rad/s); default: the class band's w_max");
    command->add_option("--samples", options->samples, "Number of frequencies, 2 to 1e7")
        ->capture_default_str();
    addFormatOption(*command, options->format, {Format::Table, Format::Csv, Format::Json});
    command->callback([options] { run(*options); });
}

} // namespace seastate::app
