// A scenario session (core SeaSession) stepped to a time, with its live components as a Sea.
#include "Arrays.h"
#include "Bindings.h"
#include "SeaObject.h"

#include <seastate/core/Angles.h>
#include <seastate/core/SeaSession.h>

#include <memory>
#include <scenario/ScenarioJson.h>

namespace seastate::python {
namespace {

std::unique_ptr<core::SeaSession> makeSession(const std::string& scenarioFile, double maxStep) {
    core::SessionParams params;
    params.maxStep = maxStep;
    return std::make_unique<core::SeaSession>(app::loadScenarioFile(scenarioFile), params);
}

/// The live components now, with the band, class and diagnostics of the current wind's sea
/// (as `seastate components --scenario` reports them).
std::unique_ptr<Sea> liveSea(const core::SeaSession& session) {
    auto sea = std::make_unique<Sea>();
    sea->set = core::buildComponents(session.model().currentSea());
    sea->set.components = session.waves();
    sea->diagnostics = session.seaDiagnostics();
    return sea;
}

py::array_t<double> liveField(const core::SeaSession& session,
                              double (*get)(const core::LiveComponent&)) {
    std::vector<double> values;
    for (const core::LiveComponent& c : session.model().components()) {
        values.push_back(get(c));
    }
    return toArray(values);
}

} // namespace

void bindSession(py::module_& m) {
    py::class_<core::SeaSession>(m, "Session",
                                 R"doc(A scenario's sea through time (core SeaSession).

Reads a scenario file (JSON, docs/scenarios.md) and starts at t = 0 in its first wind; the wind
model (docs/wind-model.md) is stepped on a fixed grid of max_step (s) (a time between grid points
is a copy stepped from the last one), so the state at t does not depend on the times asked for.)doc")
        .def(py::init(&makeSession), py::arg("scenario_file"),
             py::arg("max_step") = core::kDefaultSessionStep,
             "Opens scenario_file; max_step: the longest wind-model step (s), in (0, 1e9].")
        .def(
            "advance_to",
            [](core::SeaSession& session, double t) {
                py::gil_scoped_release release;
                session.advanceTo(t);
            },
            py::arg("t"), "Advances to time t (s), finite and >= time. Runs without the GIL.")
        .def(
            "set_wind",
            [](core::SeaSession& session, double speed, double directionDeg) {
                session.setWind(speed, core::degToRad(directionDeg));
            },
            py::arg("speed"), py::arg("direction"),
            "Sets the wind by hand from now on: speed (m/s), direction (deg, toward, from +x "
            "toward +z).")
        .def_property_readonly("time", &core::SeaSession::time, "The session's time (s).")
        .def(
            "sea", &liveSea,
            R"doc(The live components now as a Sea (arrays, surface, gauge): their current amplitudes;
band, sea_state_class and diagnostics are the current wind's.)doc")
        .def_property_readonly(
            "ids",
            [](const core::SeaSession& session) {
                std::vector<std::uint64_t> ids;
                for (const core::LiveComponent& c : session.model().components()) {
                    ids.push_back(c.id);
                }
                return py::array_t<std::uint64_t>(static_cast<py::ssize_t>(ids.size()), ids.data());
            },
            "Component ids (uint64), unique and increasing in order of creation.")
        .def_property_readonly(
            "target",
            [](const core::SeaSession& session) {
                return liveField(session, [](const core::LiveComponent& c) { return c.target; });
            },
            "The amplitudes a' the current wind asks for (m), one per live component.")
        .def_property_readonly(
            "hs", [](const core::SeaSession& session) { return session.diagnostics().hs; },
            "Hs of the live components now, 4 sqrt(sum a^2 / 2) (m).")
        .def_property_readonly(
            "hs_target",
            [](const core::SeaSession& session) { return session.diagnostics().hsTarget; },
            "Hs of the target amplitudes (m).");
}

} // namespace seastate::python
