// `seastate stats`: statistics of an elevation record (a CSV of t and eta, such as the output of
// `seastate probe`): Hs, Hm0, periods, wave and crest heights against Rayleigh, repetition.
#include <seastate/app/cli/Commands.h>
#include <seastate/app/cli/ModelOptions.h>
#include <seastate/app/cli/TextOutput.h>
#include <seastate/app/cli/UsageError.h>
#include <seastate/app/measured/MeasuredFiles.h>
#include <seastate/app/scenario/ScenarioJson.h>
#include <seastate/core/common/Angles.h>
#include <seastate/core/common/CsvText.h>
#include <seastate/core/common/Limits.h>
#include <seastate/core/common/NumberText.h>
#include <seastate/core/common/Quoted.h>
#include <seastate/core/records/RecordStatistics.h>
#include <seastate/core/spectra/Spectrum.h>
#include <seastate/core/wind/WindSchedule.h>
#include <seastate/vis/charts/RecordPlots.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace seastate::app {
namespace {

struct StatsOptions {
    std::string file;
    std::string column; ///< elevation column; empty = chosen from the header (elevationColumn)
    int segment = 0;
    std::string format;
    std::string plot;                             ///< prefix of the PNG charts; empty = none
    int digits = core::limits::kDefaultPrecision; ///< --precision of the table and CSV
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
    constexpr double kTwoPi = 2.0 * core::kPi;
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

/// A header cell's name: "eta_1 (m)" -> "eta_1" (SeaState's CSV names their unit so).
std::string cellName(const std::string& cell) {
    const std::size_t unit = cell.find(" (");
    return unit != std::string::npos && cell.back() == ')' ? cell.substr(0, unit) : cell;
}

/// Whether `name` is `quantity` or a numbered one, `quantity_N` (probe's columns of point N).
bool isNumbered(const std::string& name, const std::string& quantity) {
    return name.size() > quantity.size() + 1 && name.compare(0, quantity.size(), quantity) == 0 &&
           name[quantity.size()] == '_' &&
           name.find_first_not_of("0123456789", quantity.size() + 1) == std::string::npos;
}

/// The elevation column of a header's names: --column when given, else eta (a gauge record's
/// eta_N when it holds one gauge), else dy (a rest-point record's dy_N when it holds one point).
/// Returns names.size() when there is none; throws UsageError when the choice is ambiguous.
std::size_t elevationColumn(const std::vector<std::string>& names, const std::string& wanted,
                            const std::string& where) {
    const auto find = [&names](const std::string& name) {
        return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) -
                                        names.begin());
    };
    if (!wanted.empty()) {
        return find(cellName(wanted));
    }
    for (const char* quantity : {"eta", "dy"}) {
        if (find(quantity) < names.size()) {
            return find(quantity);
        }
        std::vector<std::size_t> numbered;
        for (std::size_t i = 0; i < names.size(); ++i) {
            if (isNumbered(names[i], quantity)) {
                numbered.push_back(i);
            }
        }
        if (numbered.size() == 1) {
            return numbered.front();
        }
        if (numbered.size() > 1) {
            std::string message = where;
            message += "the record has " + std::to_string(numbered.size()) + " ";
            message += quantity;
            message += " columns (";
            for (std::size_t i = 0; i < numbered.size() && i < 4; ++i) {
                message += (i > 0 ? ", " : "") + names[numbered[i]];
            }
            message += numbered.size() > 4 ? ", ...)" : ")";
            message += ": choose one with --column, such as --column " + names[numbered.front()];
            throw UsageError(message);
        }
    }
    return names.size();
}

/// Reads the t and eta columns; throws UsageError naming the file and line.
/// `column` is set to the elevation column's name.
void readRecord(const StatsOptions& o, std::vector<double>& t, std::vector<double>& eta,
                std::string& column) {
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
        const std::vector<std::string> fields = core::splitCsvLine(line);
        const std::string where = o.file + " line " + std::to_string(number) + ": ";
        if (!header) {
            std::vector<std::string> names;
            names.reserve(fields.size());
            for (const std::string& field : fields) {
                names.push_back(cellName(field));
            }
            tColumn = static_cast<std::size_t>(std::find(names.begin(), names.end(), "t") -
                                               names.begin());
            etaColumn = elevationColumn(names, o.column, where);
            if (tColumn == fields.size() || etaColumn == fields.size()) {
                std::string message = where;
                message += "expected a header with a t column and " +
                           (o.column.empty() ? std::string("an eta (or eta_1, dy) column")
                                             : "a " + core::quoteToken(o.column) + " column") +
                           " (found " + core::quoteToken(line, 60) + ")";
                throw UsageError(message);
            }
            column = names[etaColumn];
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
    std::string column;
    readRecord(o, t, eta, column);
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
    const auto fmt = [&o](double value) { return formatNumber(value, o.digits); };
    const std::string unresolved =
        "not resolved: the record (" + fmt(s.duration) + " s) is shorter than " +
        fmt(core::limits::kResolvedRecordPeakPeriods) +
        " peak periods at the spectrum's resolution (df " + fmt(s.df) + " Hz)";
    const auto shown = [&](const std::string& name, double value) {
        return name == "tp" && !s.tpResolved ? unresolved : fmt(value);
    };
    std::ostringstream out;
    const Format format = parseFormat(o.format);
    if (format == Format::Json) {
        nlohmann::json j;
        j["column"] = column;
        nlohmann::json units = nlohmann::json::object();
        for (const auto& [name, value, unit] : rows) {
            j[name] = value;
            if (!unit.empty()) {
                units[name] = unit;
            }
        }
        units["f"] = "Hz";
        for (const char* density : {"S", "S_low", "S_high"}) {
            units[density] = "m^2/Hz";
        }
        j["units"] = units;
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
        // A column name that is not UTF-8 is written with U+FFFD, not refused.
        out << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
    } else if (format == Format::Csv) {
        // One row under a header of named units, as every CSV SeaState writes; a peak period
        // the record does not resolve is an empty cell, flagged by tp_resolved.
        std::vector<Column> columns;
        std::string values;
        for (const auto& [name, value, unit] : rows) {
            columns.push_back({name, unit});
            values += (values.empty() ? "" : ",") +
                      (name == "tp" && !s.tpResolved ? std::string() : fmt(value));
        }
        columns.push_back({"tp_resolved", ""});
        out << headerLine(columns) << '\n' << values << ',' << (s.tpResolved ? 1 : 0) << '\n';
    } else {
        out << "SeaState record statistics: " << core::quotePath(o.file) << ", column "
            << core::quoteToken(column) << '\n';
        for (const auto& [name, value, unit] : rows) {
            std::string label = name;
            label.resize(24, ' ');
            const bool number = name != "tp" || s.tpResolved;
            out << "  " << label << shown(name, value)
                << (unit.empty() || !number ? "" : " " + unit) << '\n';
        }
        out << "  wave heights: P(H > x Hs) observed / Rayleigh exp(-2 x^2)\n";
        for (const core::Exceedance& e : s.heights) {
            out << "    x = " << fmt(e.level) << "  " << fmt(e.observed) << " / " << fmt(e.rayleigh)
                << '\n';
        }
        out << "  crests: P(C > x Hs / 2) observed / Rayleigh exp(-2 x^2)\n";
        for (const core::Exceedance& e : s.crests) {
            out << "    x = " << fmt(e.level) << "  " << fmt(e.observed) << " / " << fmt(e.rayleigh)
                << '\n';
        }
        if (s.repeatCorrelation > 0.9) {
            out << "  the record repeats itself: correlation " << fmt(s.repeatCorrelation)
                << " at a lag of " << fmt(s.repeatLag)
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
    command->add_option("--column", o->column,
                        "Elevation column; default: eta, or the one eta_N of a one-gauge "
                        "`probe --gauge` record, else dy or the one dy_N (a record of several "
                        "points needs it)");
    command
        ->add_option("--segment", o->segment,
                     "Welch segment length (samples), a power of two; 0 = automatic")
        ->capture_default_str();
    addFormatOption(*command, o->format, {Format::Table, Format::Csv, Format::Json});
    addPrecisionOption(*command, o->digits);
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
