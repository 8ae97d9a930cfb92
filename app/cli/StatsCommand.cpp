// `seastate stats`: statistics of an elevation record (a CSV of t and eta, such as the output of
// `seastate probe`): Hs, Hm0, periods, wave and crest heights against Rayleigh, repetition.
#include "Commands.h"
#include "MeasuredFiles.h"
#include "ModelOptions.h"
#include "TextOutput.h"
#include "UsageError.h"

#include <seastate/core/Limits.h>
#include <seastate/core/NumberText.h>
#include <seastate/core/Quoted.h>
#include <seastate/core/RecordStatistics.h>
#include <seastate/core/Spectrum.h>
#include <seastate/core/WindSchedule.h>
#include <seastate/vis/RecordPlots.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <scenario/ScenarioJson.h>
#include <sstream>
#include <stdexcept>

namespace seastate::app {
namespace {

struct StatsOptions {
    std::string file;
    std::string column; ///< eta column; empty = "eta", else "dy"
    int segment = 0;
    std::string format;
    std::string plot;     ///< prefix of the PNG charts; empty = none
    std::string scenario; ///< --plot's target: the scenario the record was taken of; empty = none
};

/// The target S(f) (m^2/Hz) of `scenario`'s steady sea under its wind at time t (s), at the
/// Welch frequencies f (Hz): S(f) = 2 pi S(w) at w = 2 pi f.
vis::RecordTarget plotTarget(const std::string& path, double t, const std::vector<double>& f) {
    core::Scenario scenario;
    try {
        scenario = loadScenarioFile(path);
    } catch (const std::exception& error) {
        throw UsageError("--scenario: " + std::string(error.what()));
    }
    const core::WindState wind = core::WindSchedule(scenario.wind).at(t);
    std::unique_ptr<core::Spectrum> spectrum;
    try {
        spectrum =
            core::makeSpectrum(scenario.seaParams(wind.speed, wind.direction).spectrumParams());
    } catch (const std::exception& error) {
        throw UsageError("--scenario " + core::quotePath(path) +
                         ": no target spectrum: " + error.what());
    }
    constexpr double kTwoPi = 6.28318530717958647692;
    vis::RecordTarget target;
    for (const double frequency : f) {
        if (frequency > 0.0) {
            target.frequency.push_back(frequency);
            target.density.push_back(kTwoPi * spectrum->density(kTwoPi * frequency));
        }
    }
    target.label =
        "target S(f), " + formatNumber(wind.speed) + " m/s at t = " + formatNumber(t) + " s";
    return target;
}

std::vector<std::string> splitCsv(const std::string& line) {
    std::vector<std::string> fields;
    std::istringstream in(line);
    std::string field;
    while (std::getline(in, field, ',')) {
        const auto a = field.find_first_not_of(" \t\r");
        const auto b = field.find_last_not_of(" \t\r");
        fields.push_back(a == std::string::npos ? "" : field.substr(a, b - a + 1));
    }
    // getline yields no field after a final comma; the empty cell is a column all the same.
    if (!line.empty() && line.back() == ',') {
        fields.emplace_back();
    }
    return fields;
}

/// Reads the t and eta columns; throws UsageError naming the file and line.
void readRecord(const StatsOptions& o, std::vector<double>& t, std::vector<double>& eta) {
    std::string text;
    try {
        text = readTextFile(o.file);
    } catch (const std::invalid_argument& error) {
        throw UsageError(error.what());
    }
    std::istringstream in(text);
    std::string line;
    int number = 0;
    std::size_t tColumn = 0;
    std::size_t etaColumn = 0;
    std::size_t columns = 0;
    bool header = false;
    while (std::getline(in, line)) {
        ++number;
        if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') {
            continue;
        }
        const std::vector<std::string> fields = splitCsv(line);
        const std::string where = o.file + " line " + std::to_string(number) + ": ";
        if (!header) {
            const auto find = [&fields](const std::string& name) {
                for (std::size_t i = 0; i < fields.size(); ++i) {
                    if (fields[i] == name) {
                        return i;
                    }
                }
                return fields.size();
            };
            tColumn = find("t");
            std::string wanted = o.column;
            if (wanted.empty()) {
                wanted = find("eta") < fields.size() ? "eta" : "dy";
            }
            etaColumn = find(wanted);
            if (tColumn == fields.size() || etaColumn == fields.size()) {
                std::string message = where;
                message +=
                    "expected a header with a t column and a " + wanted + " column (found \"";
                message += line.substr(0, 60);
                message += "\")";
                throw UsageError(message);
            }
            columns = fields.size();
            header = true;
            continue;
        }
        if (fields.size() != columns) {
            throw UsageError(where + "expected " + std::to_string(columns) + " columns, found " +
                             std::to_string(fields.size()));
        }
        for (const std::size_t c : {tColumn, etaColumn}) {
            double value = 0.0; // plain decimals only, as every text SeaState reads
            if (!core::readDecimal(fields[c], value)) {
                throw UsageError(where + "expected a number, found " + core::quoteToken(fields[c]));
            }
            // Bounded, so that no statistic of the record overflows to inf.
            const core::limits::RealRange& range =
                c == tColumn ? core::limits::kRecordTime : core::limits::kRecordElevation;
            if (!range.contains(value)) {
                throw UsageError(where + (c == tColumn ? "t" : "eta") + " must be in " +
                                 core::limits::toString(range) + (c == tColumn ? " s" : " m") +
                                 " (got " + fields[c] + ")");
            }
            (c == tColumn ? t : eta).push_back(value);
        }
    }
    if (!header) {
        throw UsageError(o.file + ": expected a CSV record with a header, found an empty file");
    }
}

void run(const StatsOptions& o) {
    if (!o.scenario.empty() && o.plot.empty()) {
        throw UsageError("--scenario gives --plot its target: it needs --plot PREFIX");
    }
    if (!o.plot.empty() && std::getenv("DISPLAY") == nullptr) {
        // Checked before any work: Debian's VTK renders only through GLX.
        throw std::runtime_error("--plot needs an X display (VTK renders through GLX here); "
                                 "without one, run it as: xvfb-run -a seastate stats ... --plot " +
                                 core::quotePath(o.plot));
    }
    std::vector<double> t;
    std::vector<double> eta;
    readRecord(o, t, eta);
    core::RecordOptions options;
    options.segment = o.segment;
    core::RecordStatistics s;
    try {
        s = core::analyseRecord(t, eta, options);
    } catch (const std::invalid_argument& error) {
        throw UsageError(core::quotePath(o.file) + ": " + error.what());
    }
    if (!o.plot.empty()) {
        // The target of the wind at the record's end: a record taken during a wind change is
        // compared with the sea the wind was making then.
        const vis::RecordTarget target = o.scenario.empty()
                                             ? vis::RecordTarget{}
                                             : plotTarget(o.scenario, t.back(), s.frequency);
        vis::writeRecordPlots(s, o.plot + "-spectrum.png", o.plot + "-heights.png",
                              o.scenario.empty() ? nullptr : &target);
    }
    const std::vector<std::tuple<std::string, double, std::string>> rows = {
        {"samples", s.samples, ""},
        {"dt", s.dt, "s"},
        {"duration", s.duration, "s"},
        {"mean", s.mean, "m"},
        {"sigma", s.sigma, "m"},
        {"hs", s.hs, "m"},
        {"hm0", s.hm0, "m"},
        {"tp", s.tp, "s"},
        {"df", s.df, "Hz"},
        {"segment", s.segment, ""},
        {"segments", s.segments, ""},
        {"dof", s.dof, ""},
        {"tm02", s.tm02, "s"},
        {"tz", s.tz, "s"},
        {"waves", s.waves, ""},
        {"hmax", s.hmax, "m"},
        {"h_third", s.hThird, "m"},
        {"hrms", s.hrms, "m"},
        {"hrms_rayleigh", std::sqrt(8.0) * s.sigma, "m"},
        {"crest_max", s.crestMax, "m"},
        {"p_h_above_hs", s.heights[1].observed, ""},
        {"p_crest_above_hs_half", s.crests[1].observed, ""},
        {"rayleigh_e_minus_2", std::exp(-2.0), ""},
        {"repeat_lag", s.repeatLag, "s"},
        {"repeat_correlation", s.repeatCorrelation, ""},
    };
    // A peak period the record cannot resolve is said so, not printed as a number.
    const std::string unresolved =
        "not resolved: the record (" + formatNumber(s.duration) + " s) is shorter than " +
        formatNumber(core::limits::kResolvedRecordPeakPeriods) +
        " peak periods at the spectrum's resolution (df " + formatNumber(s.df) + " Hz)";
    const auto shown = [&](const std::string& name, double value) {
        return name == "tp" && !s.tpResolved ? unresolved : formatNumber(value);
    };
    std::ostringstream out;
    const Format format = parseFormat(o.format);
    if (format == Format::Json) {
        nlohmann::json j;
        for (const auto& [name, value, unit] : rows) {
            j[name] = value;
        }
        j["tp_resolved"] = s.tpResolved;
        if (!s.tpResolved) {
            j["tp"] = nullptr;
            j["tp_note"] = unresolved;
        }
        const auto table = [](const std::vector<core::Exceedance>& list) {
            nlohmann::json a = nlohmann::json::array();
            for (const core::Exceedance& e : list) {
                a.push_back(
                    {{"level", e.level}, {"observed", e.observed}, {"rayleigh", e.rayleigh}});
            }
            return a;
        };
        j["heights"] = table(s.heights);
        j["crests"] = table(s.crests);
        j["spectrum"] = {{"f", s.frequency},
                         {"S", s.density},
                         {"S_low", s.densityLow},
                         {"S_high", s.densityHigh},
                         {"confidence", core::limits::kSpectrumConfidence},
                         {"resolved", s.tpResolved}};
        out << j.dump(2) << '\n';
    } else if (format == Format::Csv) {
        out << "quantity,value,unit\n";
        for (const auto& [name, value, unit] : rows) {
            const std::string text = shown(name, value);
            out << name << ',' << (text.find(',') == std::string::npos ? text : '"' + text + '"')
                << ',' << unit << '\n';
        }
    } else {
        out << "SeaState record statistics: " << core::quotePath(o.file) << '\n';
        for (const auto& [name, value, unit] : rows) {
            std::string label = name;
            label.resize(24, ' ');
            const bool number = name != "tp" || s.tpResolved;
            out << "  " << label << shown(name, value)
                << (unit.empty() || !number ? "" : " " + unit) << '\n';
        }
        out << "  wave heights: P(H > x Hs) observed / Rayleigh exp(-2 x^2)\n";
        for (const core::Exceedance& e : s.heights) {
            out << "    x = " << formatNumber(e.level) << "  " << formatNumber(e.observed) << " / "
                << formatNumber(e.rayleigh) << '\n';
        }
        out << "  crests: P(C > x Hs / 2) observed / Rayleigh exp(-2 x^2)\n";
        for (const core::Exceedance& e : s.crests) {
            out << "    x = " << formatNumber(e.level) << "  " << formatNumber(e.observed) << " / "
                << formatNumber(e.rayleigh) << '\n';
        }
        if (s.repeatCorrelation > 0.9) {
            out << "  the record repeats itself: correlation " << formatNumber(s.repeatCorrelation)
                << " at a lag of " << formatNumber(s.repeatLag)
                << " s (bin-centre frequencies repeat after 4 pi / dw; try --frequencies "
                << core::toString(core::FrequencySampling::Random) << ")\n";
        }
    }
    writeStdout(out.str());
}

} // namespace

void addStatsCommand(CLI::App& app) {
    auto o = std::make_shared<StatsOptions>();
    CLI::App* command = app.add_subcommand(
        "stats", "Statistics of an elevation record: a CSV with t and eta (or dy) columns");
    command->add_option("file", o->file, "CSV record (e.g. seastate probe output), plain or gzip")
        ->required();
    command->add_option("--column", o->column, "Elevation column (default eta, else dy)");
    command
        ->add_option("--segment", o->segment,
                     "Welch segment length (samples), a power of two; 0 = automatic")
        ->capture_default_str();
    addFormatOption(*command, o->format, {Format::Table, Format::Csv, Format::Json});
    command->add_option("--plot", o->plot,
                        "Also write PREFIX-spectrum.png (Welch spectrum) and PREFIX-heights.png "
                        "(heights and crests against Rayleigh); needs an X display (xvfb-run)");
    command->add_option(
        "--scenario", o->scenario,
        "With --plot: the scenario the record was taken of (seastate probe "
        "--scenario FILE); its target S(f) at the record's last time is drawn beside "
        "the Welch spectrum");
    command->callback([o] { run(*o); });
}

} // namespace seastate::app
