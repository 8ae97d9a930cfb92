// A scenario's ParaView series written from Python: the frame loop of `seastate run` (a SeaRun
// into vis ParallelExport), so the folder holds the files the command writes (docs/export.md).
#include "Bindings.h"

#include <seastate/app/run/SeaRun.h>
#include <seastate/app/run/SeaRunSource.h>
#include <seastate/app/scenario/ScenarioJson.h>
#include <seastate/core/common/Limits.h>
#include <seastate/vis/datasets/SurfaceArrays.h>
#include <seastate/vis/export/ExportWriter.h>
#include <seastate/vis/export/ParallelExport.h>

#include <memory>
#include <optional>
#include <pybind11/stl.h>
#include <string>

namespace seastate::python {
namespace {

namespace py = pybind11;

/// A number in a message, as Python prints it.
std::string number(double value) {
    return std::string(py::str(py::float_(value)));
}

/// The frames of the run: `frames` of them, or t = 0, 1/fps, ... up to the duration.
long long frameCount(const core::Scenario& scenario, std::optional<double> duration,
                     std::optional<long long> frames, double fps) {
    const std::string maxFrames =
        core::limits::bound(static_cast<double>(core::limits::kMaxRunFrames));
    if (frames) {
        if (duration) {
            throw py::value_error("give duration or frames, not both");
        }
        if (*frames < 1 || *frames > core::limits::kMaxRunFrames) {
            throw py::value_error("frames must be an integer in [1, " + maxFrames + "] (got " +
                                  std::to_string(*frames) + ")");
        }
        return *frames;
    }
    const double end = duration.value_or(scenario.output.duration);
    if (!core::limits::kWindTime.contains(end)) {
        throw py::value_error("duration must be a time in " +
                              core::limits::toString(core::limits::kWindTime) + " s (got " +
                              number(end) + ")");
    }
    const double count = vis::exportFrameNumbers(0.0, end, fps).last + 1.0;
    if (count > static_cast<double>(core::limits::kMaxRunFrames)) {
        throw py::value_error("the duration at fps " + number(fps) + " gives " + number(count) +
                              " frames; at most " + maxFrames + " are allowed");
    }
    return static_cast<long long>(count);
}

/// The scenario's surface arrays (output.arrays) as vis flags.
unsigned scenarioArrays(const core::Scenario& scenario) {
    std::string list;
    for (const std::string& name : scenario.output.arrays) {
        list += name + ",";
    }
    return list.empty() ? 0U : vis::parseSurfaceArrays(list);
}

/// Opens the folder; its refusals are ValueError (nothing was changed), as the command line's
/// are bad input.
std::unique_ptr<vis::ParallelExport> openExport(const vis::ExportOptions& options,
                                                unsigned arrays) {
    try {
        return std::make_unique<vis::ParallelExport>(options, arrays);
    } catch (const vis::DirectoryNotEmpty& error) {
        throw py::value_error(std::string(error.what()) + "; use force=True to write there anyway");
    } catch (const vis::NotAFolder& error) {
        throw py::value_error(error.what());
    } catch (const vis::ForeignFile& error) {
        throw py::value_error(error.what());
    }
}

py::dict writeSeries(const std::string& scenarioFile, const std::string& out,
                     std::optional<double> duration, std::optional<long long> frames,
                     std::optional<double> fps, bool force) {
    const core::Scenario scenario = app::loadScenarioFile(scenarioFile);
    app::FrameClock clock;
    clock.fps = fps.value_or(scenario.output.fps);
    if (!core::limits::kFps.contains(clock.fps)) {
        throw py::value_error("fps must be a number in " +
                              core::limits::toString(core::limits::kFps) + " (got " +
                              number(clock.fps) + ")");
    }
    const long long count = frameCount(scenario, duration, frames, clock.fps);
    const unsigned arrays = scenarioArrays(scenario);
    vis::ExportOptions options;
    options.directory = out;
    options.compression = scenario.output.compression;
    options.force = force;
    app::SeaRun sea(scenario, clock);
    const std::unique_ptr<vis::ParallelExport> exporter = openExport(options, arrays);

    // Ctrl-C: Python's signal handlers run when asked, on this thread, with the GIL; the export
    // then stops after the frames being written, and KeyboardInterrupt is raised.
    bool interrupted = false;
    const auto stop = [&interrupted] {
        if (!interrupted) {
            const py::gil_scoped_acquire gil;
            interrupted = PyErr_CheckSignals() != 0;
        }
        return interrupted;
    };
    sea.setStopRequest(stop);
    vis::ExportResult result;
    {
        const py::gil_scoped_release release;
        result = exporter->run(count, app::SeaRunSource(sea), stop);
    }
    if (interrupted) {
        throw py::error_already_set();
    }
    const vis::ExportWriter& writer = exporter->writer();
    if (!result.failure.empty()) {
        throw std::runtime_error(result.failure + " (" + writer.directory() + " holds the " +
                                 std::to_string(writer.frameCount()) +
                                 " complete frames written before)");
    }
    py::dict summary;
    summary["frames"] = writer.frameCount();
    summary["bytes"] = writer.bytesWritten();
    summary["seconds"] = result.seconds;
    summary["directory"] = writer.directory();
    return summary;
}

} // namespace

void bindSeries(py::module_& m) {
    m.def(
        "write_series", &writeSeries, py::arg("scenario_file"), py::arg("out"), py::kw_only(),
        py::arg("duration") = py::none(), py::arg("frames") = py::none(),
        py::arg("fps") = py::none(), py::arg("force") = false,
        R"doc(Simulates a scenario and writes its ParaView series into the folder out, as `seastate run`.

scenario_file: a scenario (JSON, docs/scenarios.md). The frames are t = 0, 1/fps, ... up to
duration (s), or `frames` of them; fps (1/s), duration and the surface arrays and compression
default to the scenario's output. The folder gets surface.pvd with one surface_NNNNNN.vtp per
frame, components.pvd with its .vtp files, spectrum.csv and components.csv (docs/export.md):
the files `seastate run --scenario FILE --out OUT` writes. The folder is created when missing; a
folder with other files is refused unless force (SeaState's series files there are replaced).
Every file is complete or absent, and surface.pvd lists every complete frame at any moment.
Returns a dict: frames, bytes (written), seconds (wall clock), directory. Raises ValueError for
a bad scenario, option or folder (nothing is written then), RuntimeError for a write error (the
frames before it stay listed), KeyboardInterrupt on Ctrl-C (after the frames being written).
Runs without the GIL.)doc");
}

} // namespace seastate::python
