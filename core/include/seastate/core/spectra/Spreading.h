// Directional spreading functions D(theta) for the half-plane of directions around the wind.
#pragma once

#include <seastate/core/common/Names.h>

#include <memory>
#include <string>

namespace seastate::core {

enum class SpreadingModel { Ittc, PaperLiteral, Cos2s };

template <>
struct NameTable<SpreadingModel> {
    static constexpr const char* kWhat = "spreading";
    static constexpr std::array<NamedValue<SpreadingModel>, 3> kTable{{
        {SpreadingModel::Ittc, "ittc", "ITTC cos^2"},
        {SpreadingModel::PaperLiteral, "paper-literal", "paper-literal cos^2(theta/2)"},
        {SpreadingModel::Cos2s, "cos2s", "cos-2s"},
    }};
};

/// A directional spreading function D(theta) (1/rad) of the direction theta relative to the
/// wind (rad). SeaState simulates |theta| <= pi/2 (seed paper section 3.1.4).
class Spreading {
public:
    virtual ~Spreading() = default;
    /// Model name as used on the command line and in files.
    virtual std::string name() const = 0;
    /// D(theta) (1/rad) for theta relative to the wind (rad), any real value.
    virtual double density(double theta) const = 0;
    /// Whether the component set rescales its discrete direction weights so that
    /// sum_j D(theta_j) dtheta = 1 (true for every model except the paper's literal form).
    virtual bool normaliseDiscrete() const { return true; }
};

/// ITTC cos^2: D(theta) = (2/pi) cos^2(theta) for |theta| <= pi/2, 0 outside; integrates to 1.
/// This is what the paper's eq. 2 means; it is SeaState's default.
class IttcSpreading final : public Spreading {
public:
    std::string name() const override { return toString(SpreadingModel::Ittc); }
    double density(double theta) const override;
};

/// The paper's eq. 2 exactly as printed: D(theta) = (2/pi) cos^2(theta / 2). Over the simulated
/// half-plane it integrates to 1 + 2/pi (energy overstated by 64 %); kept unnormalised, for
/// comparison.
class PaperLiteralSpreading final : public Spreading {
public:
    std::string name() const override { return toString(SpreadingModel::PaperLiteral); }
    double density(double theta) const override;
    bool normaliseDiscrete() const override { return false; }
};

/// Longuet-Higgins et al. (1963) cos-2s: D(theta) = C(s) cos^(2s)(theta / 2) on [-pi, pi] with
/// C(s) = 2^(2s-1) Gamma(s+1)^2 / (pi Gamma(2s+1)), normalised over the full circle. SeaState keeps
/// |theta| <= pi/2 and rescales the discrete weights, so the energy outside the half-plane is
/// redistributed inside it (for s = 10 it is 1.3e-5 of the total).
class Cos2sSpreading final : public Spreading {
public:
    /// Throws std::invalid_argument unless s is finite and in (0, 1000].
    explicit Cos2sSpreading(double s);
    std::string name() const override { return toString(SpreadingModel::Cos2s); }
    double density(double theta) const override;
    double s() const { return m_s; }

private:
    double m_s;
    double m_norm = 0.0; ///< C(s) (1/rad)
};

struct SpreadingParams {
    SpreadingModel model = SpreadingModel::Ittc;
    double s = 10.0; ///< cos-2s exponent parameter (dimensionless)
};

/// Builds the chosen spreading. Throws std::invalid_argument for out-of-range parameters.
std::unique_ptr<Spreading> makeSpreading(const SpreadingParams& params);

} // namespace seastate::core
