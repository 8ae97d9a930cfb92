// A scenario session (core SeaSession) stepped to a time, with its live components as a Sea.
#include "Arrays.h"
#include "Bindings.h"
#include "SeaObject.h"

#include <seastate/app/scenario/ScenarioJson.h>
#include <seastate/core/common/Angles.h>
#include <seastate/core/session/SeaSession.h>

#include <memory>
#include <mutex>

namespace seastate::python {
namespace {

/// A session and the lock that lets one call at a time use it (core's is not thread-safe, and
/// advance_to runs without the GIL).
struct Session {
    Session(const core::Scenario& scenario, const core::SessionParams& params)
        : session(scenario, params) {}
    core::SeaSession session;
    std::mutex mutex;
};

std::unique_ptr<Session> makeSession(const std::string& scenarioFile, double maxStep) {
    core::SessionParams params;
    params.maxStep = maxStep;
    return std::make_unique<Session>(app::loadScenarioFile(scenarioFile), params);
}

/// f(session) under the session's lock.
template <typename F>
auto locked(F f) {
    return [f](Session& s) {
        const std::lock_guard<std::mutex> lock(s.mutex);
        return f(s.session);
    };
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

py::array_t<std::uint64_t> liveIds(const core::SeaSession& session) {
    std::vector<std::uint64_t> ids;
    for (const core::LiveComponent& c : session.model().components()) {
        ids.push_back(c.id);
    }
    return py::array_t<std::uint64_t>(static_cast<py::ssize_t>(ids.size()), ids.data());
}

} // namespace

void bindSession(py::module_& m) {
    py::class_<Session>(m, "Session", R"doc(A scenario's sea through time (core SeaSession).

Reads a scenario file (JSON, docs/scenarios.md) and starts at t = 0 in its first wind; the wind
model (docs/wind-model.md) is stepped on a fixed grid of max_step (s) (a time between grid points
is a copy stepped from the last one), so the state at t does not depend on the times asked for.
One call at a time uses a session (the others wait).)doc")
        .def(py::init(&makeSession), py::arg("scenario_file"),
             py::arg("max_step") = core::kDefaultSessionStep,
             "Opens scenario_file; max_step: the longest wind-model step (s), in (0, 1e9].")
        .def(
            "advance_to",
            [](Session& s, double t) {
                py::gil_scoped_release release;
                const std::lock_guard<std::mutex> lock(s.mutex);
                s.session.advanceTo(t);
            },
            py::arg("t"), "Advances to time t (s), finite and >= time. Runs without the GIL.")
        .def(
            "set_wind",
            [](Session& s, double speed, double directionDeg) {
                const std::lock_guard<std::mutex> lock(s.mutex);
                s.session.setWind(speed, core::degToRad(directionDeg));
            },
            py::arg("speed"), py::arg("direction"),
            "Sets the wind by hand from now on: speed (m/s), direction (deg, toward, from +x "
            "toward +z).")
        .def_property_readonly("time", locked([](const core::SeaSession& s) { return s.time(); }),
                               "The session's time (s).")
        .def(
            "sea", locked(&liveSea),
            R"doc(The live components now as a Sea (arrays, surface, gauge): their current amplitudes;
band, sea_state_class and diagnostics are the current wind's.)doc")
        .def_property_readonly(
            "ids", locked(&liveIds),
            "Component ids (uint64), unique and increasing in order of creation.")
        .def_property_readonly(
            "target", locked([](const core::SeaSession& s) {
                return liveField(s, [](const core::LiveComponent& c) { return c.target; });
            }),
            "The amplitudes a' the current wind asks for (m), one per live component.")
        .def_property_readonly("hs",
                               locked([](const core::SeaSession& s) { return s.diagnostics().hs; }),
                               "Hs of the live components now, 4 sqrt(sum a^2 / 2) (m).")
        .def_property_readonly(
            "hs_target", locked([](const core::SeaSession& s) { return s.diagnostics().hsTarget; }),
            "Hs of the target amplitudes (m).");
}

} // namespace seastate::python
