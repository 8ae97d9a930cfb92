// The one reader of numbers in text SeaState is handed (CSV and NDBC spectra, stats records, the
// sea-state table, the command line's coordinate pairs): plain decimals only, as a person writes
// them and as SeaState writes them; and the one writer of numbers as text (tables, CSV, messages).
#pragma once

#include <string>
#include <string_view>

namespace seastate::core {

/// Reads all of `text` as a finite decimal number: an optional sign, digits with an optional
/// decimal point (at least one digit), an optional exponent ("e-3", "E+08"). No hexadecimal
/// ("0x10", "0x1p3"), no "inf" or "nan", no spaces, no digit separators, independent of the
/// locale. Returns false for anything else and for a value beyond double's range (1e400, 1e-400),
/// leaving `value` unchanged then.
bool readDecimal(std::string_view text, double& value);

/// `value` with `significant` significant digits, as printf's %g writes it ("0.1", "1.5e-07",
/// "1e+06"), independent of the locale; "inf", "-inf" and "nan" spelled out. `significant` is
/// clamped to [1, 17] (17 digits read back as the same double).
std::string formatDecimal(double value, int significant);

} // namespace seastate::core
