// Statistics of a surface-elevation record (core RecordStatistics) on NumPy arrays.
#include "Arrays.h"
#include "Bindings.h"

#include <seastate/core/records/RecordStatistics.h>

namespace seastate::python {
namespace {

py::list exceedances(const std::vector<core::Exceedance>& rows) {
    py::list out;
    for (const core::Exceedance& row : rows) {
        py::dict d;
        d["level"] = row.level;
        d["observed"] = row.observed;
        d["rayleigh"] = row.rayleigh;
        out.append(d);
    }
    return out;
}

py::dict recordStatistics(const py::object& t, const py::object& eta, int segment,
                          double minimumRepeatLag) {
    const auto [times, values] = viewPair(t, "t", eta, "eta");
    core::RecordOptions options;
    options.segment = segment;
    options.minimumRepeatLag = minimumRepeatLag;
    core::RecordStatistics s;
    {
        py::gil_scoped_release release;
        s = core::analyseRecord(std::vector<double>(times.data, times.data + times.size),
                                std::vector<double>(values.data, values.data + values.size),
                                options);
    }
    py::dict out;
    out["samples"] = s.samples;
    out["dt"] = s.dt;
    out["duration"] = s.duration;
    out["mean"] = s.mean;
    out["sigma"] = s.sigma;
    out["hs"] = s.hs;
    out["hm0"] = s.hm0;
    out["tp"] = s.tp;
    out["tm02"] = s.tm02;
    out["tz"] = s.tz;
    out["waves"] = s.waves;
    out["hmax"] = s.hmax;
    out["h_third"] = s.hThird;
    out["hrms"] = s.hrms;
    out["crest_max"] = s.crestMax;
    out["heights"] = exceedances(s.heights);
    out["crests"] = exceedances(s.crests);
    out["repeat_lag"] = s.repeatLag;
    out["repeat_correlation"] = s.repeatCorrelation;
    out["frequency"] = toArray(s.frequency);
    out["density"] = toArray(s.density);
    return out;
}

} // namespace

void bindRecords(py::module_& m) {
    m.def(
        "record_statistics", &recordStatistics, py::arg("t"), py::arg("eta"),
        py::arg("segment") = 0, py::arg("minimum_repeat_lag") = 0.0,
        R"doc(Statistics of an elevation record eta (m) sampled at times t (s), as `seastate stats`.

t, eta: 1-D float64 arrays of one length (n >= 64, t evenly spaced). The mean is removed first.
Returns a dict: hs = 4 sigma (m); hm0 = 4 sqrt(m0), tp = 1 / f_peak and tm02 = sqrt(m0 / m2) (s)
of a Welch spectrum (Welch 1967: Hann windows of `segment` samples, a power of two, 0 = chosen,
50 % overlap; frequency in Hz and density in m^2/Hz); zero up-crossing waves: tz (s), waves,
hmax, h_third (H1/3), hrms (m), crest_max (m); heights and crests: observed exceedance against
Rayleigh's exp(-2 x^2); repeat_lag (s) and repeat_correlation, the autocorrelation's largest
maximum beyond minimum_repeat_lag (s, 0 = 20 tz). The arrays are copied once (core takes
std::vector). Runs without the GIL.)doc");
}

} // namespace seastate::python
