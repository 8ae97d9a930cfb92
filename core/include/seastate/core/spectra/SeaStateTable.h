// The sea-state table (seed paper Table 1): which frequency band and step to simulate for a wind.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace seastate::core {

/// A simulated frequency band: n bins of width dw from wMin to wMax = wMin + n dw (rad/s).
/// Component frequencies are bin centres w_i = wMin + (i - 0.5) dw, i = 1..n.
struct FrequencyBand {
    double wMin = 0.0; ///< lower edge (rad/s)
    double wMax = 0.0; ///< upper edge (rad/s)
    double dw = 0.0;   ///< bin width (rad/s)
    int count = 0;     ///< number of bins n

    /// Centre of bin i, 0-based (rad/s).
    double centre(int i) const { return wMin + (i + 0.5) * dw; }
    /// Whether w lies in [wMin, wMax).
    bool contains(double w) const { return w >= wMin && w < wMax; }

    /// A band from its edges and step; n = (wMax - wMin) / dw must be a whole number (to 1e-6).
    /// Throws std::invalid_argument unless 0 <= wMin < wMax, dw > 0, all finite, and
    /// n <= maxCount.
    static FrequencyBand fromEdges(double wMin, double wMax, double dw, int maxCount = 100000);
};

/// One row of the table: a class of wind speeds [uLo, uHi) (m/s) and its band.
struct SeaStateClass {
    int number = 0;   ///< 1..6 in the paper
    std::string name; ///< e.g. "moderate"
    double uLo = 0.0; ///< lowest wind speed of the class (m/s), inclusive
    double uHi = 0.0; ///< upper bound (m/s), exclusive; +inf for the last class
    FrequencyBand band;
};

/// The ordered classes; lookup by wind speed. Immutable.
class SeaStateTable {
public:
    /// Parses CSV text with header `class,name,u_lo,u_hi,w_lo,w_hi,dw,count`; lines starting with
    /// '#' are comments. Throws std::invalid_argument naming the line and column on malformed
    /// input, when classes do not tile [0, inf) in order, or when a count disagrees with its band.
    static SeaStateTable fromCsv(std::string_view text);
    /// The table compiled in from data/sea_states.csv.
    static const SeaStateTable& builtin();

    /// The class whose [uLo, uHi) holds windSpeed (m/s). Throws std::invalid_argument for a
    /// negative or non-finite speed.
    const SeaStateClass& lookup(double windSpeed) const;
    const std::vector<SeaStateClass>& classes() const { return m_classes; }

private:
    explicit SeaStateTable(std::vector<SeaStateClass> classes);
    std::vector<SeaStateClass> m_classes;
};

} // namespace seastate::core
