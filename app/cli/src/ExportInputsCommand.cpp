// `seastate export-inputs`: ready-to-use wave inputs for the engineering tools (OpenFAST,
// olaFlow, waves2Foam, WEC-Sim) from any sea SeaState makes (a wind, a scenario at a time, a
// buoy record), with a README.txt of the settings each needs, written into an output folder with
// the export's file rules (docs/interop.md).
#include <seastate/app/cli/Commands.h>
#include <seastate/app/cli/FolderRefusals.h>
#include <seastate/app/cli/InputTools.h>
#include <seastate/app/cli/ModelOptions.h>
#include <seastate/app/cli/NameOption.h>
#include <seastate/app/cli/TextOutput.h>
#include <seastate/app/cli/UsageError.h>
#include <seastate/app/scenario/ScenarioJson.h>
#include <seastate/core/common/Angles.h>
#include <seastate/core/common/Limits.h>
#include <seastate/core/common/Quoted.h>
#include <seastate/core/evaluation/Kinematics.h>
#include <seastate/core/interop/OlaFlowWaves.h>
#include <seastate/core/interop/OpenFastWaves.h>
#include <seastate/core/interop/OpenFoamWaves.h>
#include <seastate/core/interop/ToolWaves.h>
#include <seastate/core/interop/Waves2FoamWaves.h>
#include <seastate/core/interop/WecSimWaves.h>
#include <seastate/core/session/SeaSession.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/core/spectra/Diagnostics.h>
#include <seastate/vis/export/ExportWriter.h>
#include <seastate/vis/export/TextFolder.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace seastate::app {
namespace {

struct ExportInputsOptions {
    ModelOptions model;
    std::string tool;
    std::string out;
    bool force = false;
    std::string scenario; ///< empty = the steady sea of the model options
    double at = 0.0;      ///< scenario time (s): the tools' time 0
    double dt = 0.1;      ///< scenario step (s)
    core::OpenFastTiming timing;
    core::OpenFastGrid grid;
    double density = core::kSeaWaterDensity; ///< (kg/m^3)
};

/// Options that describe a steady sea and so cannot be combined with --scenario.
const std::vector<std::string> kModelOptionNames{
    "--wind",      "--spectrum",      "--fetch",       "--gravity",
    "--direction", "--directions",    "--spreading",   "--s",
    "--depth",     "--seed",          "--w-min",       "--w-max",
    "--dw",        "--spectrum-file", "--frequencies", "--frequency-period"};

/// The sea handed to a tool: its components, gravity and depth, and the SeaState time that is
/// the tool's time 0.
struct ToolSea {
    std::vector<core::WaveComponent> components;
    double gravity = 9.8;
    double depth = core::kDeepWater;
    double timeOrigin = 0.0;
    std::string description;
};

ToolSea seaOf(const ExportInputsOptions& o, const CLI::App& command) {
    ToolSea sea;
    if (o.scenario.empty()) {
        if (command.count("--at") > 0) {
            throw UsageError("--at needs --scenario");
        }
        const core::SeaParams params = o.model.toSeaParams();
        try {
            sea.components = core::buildComponents(params).components;
        } catch (const std::invalid_argument& error) {
            throw UsageError(error.what());
        }
        sea.gravity = params.gravity;
        sea.depth = params.depth;
        sea.description = "the steady sea of the command's model options";
        return sea;
    }
    for (const std::string& name : kModelOptionNames) {
        if (command.count(name) > 0) {
            throw UsageError(name +
                             " cannot be combined with --scenario (the scenario sets the sea)");
        }
    }
    const core::Scenario scenario = loadScenarioFile(o.scenario);
    if (!std::isfinite(o.at) || o.at < 0.0 || o.at > 1e7) {
        throw UsageError("--at must be a time in [0, 1e7] s (got " + formatNumber(o.at) + ")");
    }
    if (!core::limits::kSessionStep.contains(o.dt) || o.at / o.dt > 1e8) {
        throw UsageError("--dt must be a time step in " +
                         core::limits::toString(core::limits::kSessionStep) +
                         " s with --at / --dt at most 1e8 (got " + formatNumber(o.dt) + ")");
    }
    core::SessionParams params;
    params.maxStep = o.dt;
    core::SeaSession session(scenario, params);
    session.advanceTo(o.at);
    for (const core::LiveComponent& c : session.model().components()) {
        sea.components.push_back(c.wave);
    }
    sea.gravity = scenario.sea.gravity;
    sea.depth = scenario.sea.depth;
    sea.timeOrigin = session.time();
    sea.description = "scenario " + o.scenario + " at t = " + formatNumber(session.time()) +
                      " s (the tools' time 0), its live components frozen there";
    return sea;
}

std::string depthText(double depth) {
    return depth == core::kDeepWater ? std::string("deep water") : formatNumber(depth) + " m";
}

/// OpenFAST needs a finite WtrDpth: for a deep-water sea, a depth at which every component's
/// tanh(k h) is 1 to 1e-6 (k h >= 7.3), so OpenFAST's finite-depth sea is SeaState's.
std::string openFastDepth(const ToolSea& sea, const std::vector<core::ToolWave>& waves) {
    if (sea.depth != core::kDeepWater) {
        return formatNumber(sea.depth);
    }
    double kMin = 1e300;
    for (const core::ToolWave& c : waves) {
        kMin = std::min(kMin, c.k);
    }
    return formatNumber(std::ceil(7.3 / kMin));
}

std::string commonNotes(const ToolSea& sea, std::size_t count) {
    return "Sea: " + sea.description + "; " + std::to_string(count) +
           " linear components, gravity " + formatNumber(sea.gravity) + " m/s^2, depth " +
           depthText(sea.depth) +
           ".\nFrame: X = SeaState x (east), Y = -z (north), Z up; headings from +X toward +Y "
           "(heading = -theta).\nThe tool gets the linear sea of SeaState's components: "
           "Gerstner's horizontal motion of the surface (and its sharper crests, flatter "
           "troughs) is not in it (docs/interop.md).\n";
}

double maxFrequency(const std::vector<core::ToolWave>& waves) {
    double w = 0.0;
    for (const core::ToolWave& c : waves) {
        w = std::max(w, c.w);
    }
    return w;
}

/// The files of one tool, README.txt last. Throws UsageError for a sea the tool cannot take.
std::vector<vis::TextFile> writeTool(InputTool tool, const ToolSea& sea,
                                     const ExportInputsOptions& o) {
    const std::vector<core::ToolWave> waves = core::toolWaves(sea.components, sea.timeOrigin);
    if (waves.empty()) {
        throw UsageError("the sea has no component with a wave (a calm sea): nothing to write");
    }
    std::vector<vis::TextFile> files;
    std::string readme = "SeaState inputs for " + core::labelOf(tool) + "\n\n" +
                         commonNotes(sea, waves.size()) + "\nSettings:\n";
    if ((tool == InputTool::OpenFastElevation || tool == InputTool::WecSimElevation) &&
        o.timing.waveDt > 0.0 && std::isfinite(o.timing.waveDt) &&
        o.timing.waveTMax / o.timing.waveDt + 1.0 > core::limits::kMaxToolValues) {
        throw UsageError("--wave-tmax / --wave-dt gives more than " +
                         formatNumber(core::limits::kMaxToolValues) +
                         " samples: lower --wave-tmax or raise --wave-dt");
    }
    const std::string tmax = formatNumber(o.timing.waveTMax);
    const std::string wdt = formatNumber(o.timing.waveDt);
    switch (tool) {
    case InputTool::OpenFastComponents:
        files.push_back({"seastate.Comp", core::openFastComponents(waves, o.timing.waveTMax)});
        readme += "  WaveMod = 7, WvKinFile = \"seastate.Comp\", WaveTMax = " + tmax +
                  " (the frequency period the components were sampled with)\n"
                  "  WtrDpth = " +
                  openFastDepth(sea, waves) + ", Gravity = " + formatNumber(sea.gravity) +
                  " (OpenFAST computes k from them), MSL2SWL = 0, PtfmLocationX = "
                  "PtfmLocationY = 0\n  WaveStMod = 0, WvLowCOff = 0, WvHiCOff >= " +
                  formatNumber(maxFrequency(waves)) + " rad/s, WaveDT = " + wdt + "\n";
        break;
    case InputTool::OpenFastElevation:
        files.push_back({"seastate.Elev", core::openFastElevation(waves, o.timing)});
        readme += "  WaveMod = 5, WvKinFile = \"seastate\", WaveTMax = " + tmax +
                  ", WaveDT = " + wdt + ", WtrDpth = " + openFastDepth(sea, waves) +
                  ", Gravity = " + formatNumber(sea.gravity) +
                  "\n  WaveDir = the sea's mean heading: WaveMod 5 is long-crested, so only "
                  "the elevation at (0, 0) is SeaState's.\n";
        break;
    case InputTool::OpenFastKinematics: {
        core::KinematicsParams params;
        params.gravity = sea.gravity;
        params.depth = sea.depth;
        params.density = o.density;
        std::vector<core::WaveComponent> shifted = sea.components;
        for (core::WaveComponent& c : shifted) {
            c.phase = core::wrapPhase(c.phase - std::fmod(c.w * sea.timeOrigin, 2.0 * core::kPi));
        }
        const core::Kinematics kinematics(shifted, params);
        const long long steps = core::openFastSteps(o.timing);
        const double nodes = static_cast<double>(core::openFastGridNodes(o.grid).size());
        if ((static_cast<double>(steps) + 1.0) * nodes * 7.0 > core::limits::kMaxToolValues) {
            throw UsageError("WaveMod 6 files of " + std::to_string(steps + 1) + " steps of " +
                             formatNumber(nodes) + " nodes exceed " +
                             formatNumber(core::limits::kMaxToolValues) +
                             " values: lower --wave-tmax, raise --wave-dt or use fewer nodes");
        }
        const std::vector<std::string> texts =
            core::openFastKinematics(kinematics, o.grid, o.timing);
        for (std::size_t i = 0; i < texts.size(); ++i) {
            files.push_back(
                {std::string("seastate") + core::openFastKinematicsExtensions()[i], texts[i]});
        }
        readme += "  WaveMod = 6, WvKinFile = \"seastate\", WaveTMax = " + tmax +
                  ", WaveDT = " + wdt + ", WtrDens = " + formatNumber(o.density) +
                  ", WtrDpth = " + openFastDepth(sea, waves) +
                  "\n  NX = " + std::to_string(o.grid.nx) + ", NY = " + std::to_string(o.grid.ny) +
                  ", NZ = " + std::to_string(o.grid.nz) +
                  ", X_HalfWidth = " + formatNumber(o.grid.xHalfWidth) +
                  ", Y_HalfWidth = " + formatNumber(o.grid.yHalfWidth) +
                  ", Z_Depth = " + formatNumber(o.grid.zDepth) +
                  "\n  Eulerian linear kinematics at the nodes; \"dry\" marks a node above the "
                  "surface at that step.\n";
        break;
    }
    case InputTool::OlaFlow:
        if (sea.depth == core::kDeepWater) {
            throw UsageError("olaFlow needs the water depth of its flume: give --depth (m)");
        }
        if (sea.gravity != core::kOlaFlowGravity) {
            throw UsageError("olaFlow computes wave lengths with g = 9.81 m/s^2: use --gravity "
                             "9.81 so its waves are SeaState's");
        }
        files.push_back({"waveDict", core::olaFlowWaveDict(waves)});
        readme += "  constant/waveDict as written; the flume's still water depth " +
                  formatNumber(sea.depth) +
                  " m (olaFlow measures it from alpha.water), gravity (0 0 -9.81);\n  "
                  "x, y of the mesh = X, Y above, z up from the bed.\n";
        break;
    case InputTool::Waves2Foam:
        if (sea.depth == core::kDeepWater) {
            throw UsageError("waves2Foam's irregular waves need a finite depth: give --depth (m)");
        }
        files.push_back(
            {"waveProperties.inletCoeffs", core::waves2FoamInletCoeffs(waves, sea.depth)});
        readme += "  paste inletCoeffs into constant/waveProperties (seaLevel 0 at the still "
                  "water, g = (0 0 -" +
                  formatNumber(sea.gravity) + ")); wave numbers are given, so any g works.\n";
        break;
    case InputTool::WecSimSpectrum: {
        files.push_back(
            {"spectrumImport.txt", core::wecSimSpectrumText(core::wecSimSpectrum(waves))});
        const bool longCrested =
            std::all_of(waves.begin(), waves.end(), [&](const core::ToolWave& c) {
                return c.headingDeg == waves.front().headingDeg;
            });
        readme += "  waves = waveClass('spectrumImport'); waves.spectrumFile = "
                  "'spectrumImport.txt'; waves.direction = " +
                  (longCrested ? formatNumber(waves.front().headingDeg) +
                                     ";\n  a long-crested sea: WEC-Sim's is SeaState's everywhere"
                               : std::string("the mean heading;\n  a directional sea in one "
                                             "direction: only the record at (0, 0) is "
                                             "SeaState's")) +
                  ".\n  The BEM frequency range must hold every f (WEC-Sim drops the others); "
                  "WEC-Sim computes k from its g and water depth: set them to SeaState's.\n";
        break;
    }
    case InputTool::WecSimElevation:
        files.push_back({"elevationImport.txt",
                         core::wecSimElevationText(waves, o.timing.waveTMax, o.timing.waveDt)});
        readme += "  waves = waveClass('elevationImport'); waves.elevationFile = "
                  "'elevationImport.txt';\n  the elevation at (0, 0) every " +
                  wdt + " s for " + tmax + " s; simu.endTime <= " + tmax + ".\n";
        break;
    case InputTool::OpenFoam: {
        if (sea.depth == core::kDeepWater) {
            throw UsageError("OpenFOAM's wave model needs the tank's still water depth: give "
                             "--depth (m)");
        }
        core::OpenFoamWaveOptions foam;
        foam.waterDepth = sea.depth;
        foam.gravity = sea.gravity;
        foam.startTime = sea.timeOrigin;
        files.push_back({"waveProperties", core::openFoamWaveProperties(sea.components, foam)});
        readme += "  constant/waveProperties as written (v1912 libwaveModels, patch \"" +
                  foam.patch + "\", field " + foam.alpha +
                  "); the inlet patch's waveVelocity and waveAlpha boundary conditions;\n"
                  "  still water depth " +
                  formatNumber(sea.depth) + " m above the inlet's lowest point, g = (0 0 -" +
                  formatNumber(sea.gravity) + "), the inlet facing +X;\n  rampTime " +
                  formatNumber(foam.rampTime) +
                  " s: the sea grows from calm over the first second (docs/openfoam.md).\n";
        break;
    }
    }
    files.push_back({"README.txt", readme});
    return files;
}

void run(const ExportInputsOptions& o, const CLI::App& command) {
    const auto tool = core::parseName<InputTool>(o.tool);
    const ToolSea sea = seaOf(o, command);
    if (!core::kDensityRange.contains(o.density) || !std::isfinite(o.density)) {
        throw UsageError("--density must be in " + core::limits::toString(core::kDensityRange) +
                         " kg/m^3 (got " + formatNumber(o.density) + ")");
    }
    std::vector<vis::TextFile> files;
    try {
        files = writeTool(tool, sea, o);
    } catch (const std::invalid_argument& error) {
        throw UsageError(error.what());
    }
    std::vector<std::string> names;
    names.reserve(files.size());
    for (const vis::TextFile& f : files) {
        names.push_back(f.name);
    }
    refusalsAsUsage([&] {
        vis::checkTextFolder(o.out, names, o.force);
        vis::writeTextFolder(o.out, files, o.force);
    });
    std::string summary;
    for (const std::string& name : names) {
        summary += "wrote " + core::quotePath(o.out + "/" + name) + "\n";
    }
    writeStdout(summary);
}

} // namespace

void addExportInputsCommand(CLI::App& app) {
    auto options = std::make_shared<ExportInputsOptions>();
    CLI::App* command = app.add_subcommand(
        "export-inputs",
        "Write ready-to-use wave inputs for an engineering tool (OpenFAST, OpenFOAM, olaFlow, "
        "waves2Foam, WEC-Sim) from the linear sea of SeaState's components, with a README.txt of "
        "the "
        "settings it needs, into a folder (docs/interop.md)");
    options->model.addModelOptions(*command);
    addNameOption<InputTool>(*command, "--tool", options->tool, "The tool to write for")
        ->required();
    command->add_option("--out", options->out, "Output folder (created if missing)")->required();
    command->add_flag("--force", options->force,
                      "Write into a non-empty folder, replacing files of the same names");
    command->add_option("--scenario", options->scenario,
                        "Scenario file (JSON): its live sea at --at, the tools' time 0");
    command->add_option("--at", options->at, "Scenario time (s), >= 0")->capture_default_str();
    command->add_option("--dt", options->dt, "Scenario time step (s), > 0")->capture_default_str();
    command
        ->add_option("--wave-tmax", options->timing.waveTMax,
                     "OpenFAST's WaveTMax (s): the record length of time series, and the period "
                     "whose 2 pi / T the .Comp frequencies are multiples of")
        ->capture_default_str();
    command
        ->add_option("--wave-dt", options->timing.waveDt,
                     "OpenFAST's WaveDT (s): the step of time series")
        ->capture_default_str();
    command->add_option("--nx", options->grid.nx, "OpenFAST grid NX (WaveMod 6)")
        ->capture_default_str();
    command->add_option("--ny", options->grid.ny, "OpenFAST grid NY (WaveMod 6)")
        ->capture_default_str();
    command->add_option("--nz", options->grid.nz, "OpenFAST grid NZ (WaveMod 6)")
        ->capture_default_str();
    command->add_option("--x-half-width", options->grid.xHalfWidth, "OpenFAST X_HalfWidth (m)")
        ->capture_default_str();
    command->add_option("--y-half-width", options->grid.yHalfWidth, "OpenFAST Y_HalfWidth (m)")
        ->capture_default_str();
    command->add_option("--z-depth", options->grid.zDepth, "OpenFAST Z_Depth (m)")
        ->capture_default_str();
    command
        ->add_option("--density", options->density,
                     "Water density (kg/m^3) of the dynamic pressure (WaveMod 6)")
        ->capture_default_str();
    command->callback([options, command] { run(*options, *command); });
}

} // namespace seastate::app
