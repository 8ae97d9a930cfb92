// Directional spreading models (see Spreading.h for the formulas and sources).
#include "common/Validate.h"

#include <seastate/core/common/Angles.h>
#include <seastate/core/spectra/Spreading.h>

#include <cmath>
#include <stdexcept>

namespace seastate::core {

double IttcSpreading::density(double theta) const {
    const double t = wrapAngle(theta);
    if (std::abs(t) > 0.5 * kPi) {
        return 0.0;
    }
    const double c = std::cos(t);
    return (2.0 / kPi) * c * c;
}

double PaperLiteralSpreading::density(double theta) const {
    const double c = std::cos(0.5 * wrapAngle(theta));
    return (2.0 / kPi) * c * c;
}

Cos2sSpreading::Cos2sSpreading(double s) : m_s(s) {
    detail::requireIn("cos-2s parameter s", s, limits::kSpreadingS);
    // C(s) = 2^(2s-1) Gamma(s+1)^2 / (pi Gamma(2s+1)), through lgamma to stay finite for large s.
    m_norm = std::exp((2.0 * s - 1.0) * std::log(2.0) + 2.0 * std::lgamma(s + 1.0) - std::log(kPi) -
                      std::lgamma(2.0 * s + 1.0));
}

double Cos2sSpreading::density(double theta) const {
    return m_norm * std::pow(std::abs(std::cos(0.5 * wrapAngle(theta))), 2.0 * m_s);
}

std::unique_ptr<Spreading> makeSpreading(const SpreadingParams& params) {
    switch (params.model) {
    case SpreadingModel::Ittc:
        return std::make_unique<IttcSpreading>();
    case SpreadingModel::PaperLiteral:
        return std::make_unique<PaperLiteralSpreading>();
    case SpreadingModel::Cos2s:
        return std::make_unique<Cos2sSpreading>(params.s);
    }
    throw std::invalid_argument("unknown spreading model");
}

} // namespace seastate::core
