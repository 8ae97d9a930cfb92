// Saving charts at a chosen size: each chart is drawn alone, on a page of its own in an offscreen
// window of that size, and read back as pixels (PNG) or written as a vector file through VTK's
// GL2PS exporter (SVG, PDF or EPS: lines, markers and text as vector primitives, the text as text).
// The charts' own classes (ChartOverlays, GaugeCharts, DirectionChart) make the page; this says
// which formats there are and writes a window's vector file.
#pragma once

#include <optional>
#include <string>

class vtkRenderWindow;

namespace seastate::vis {

enum class ChartFileFormat { Png, Csv, Svg, Pdf, Eps };

/// Picture and page sizes a chart accepts (pixels, each side).
inline constexpr int kChartPageMin = 16;
inline constexpr int kChartPageMax = 8192;

/// The format a file name asks for by its extension, in any case (.png, .csv, .svg, .pdf, .eps);
/// nullopt for any other.
std::optional<ChartFileFormat> chartFileFormat(const std::string& path);
/// Whether `format` is one of the vector formats (SVG, PDF, EPS).
bool isVectorFormat(ChartFileFormat format);

/// Throws std::invalid_argument unless width and height (pixels) are within
/// [kChartPageMin, kChartPageMax].
void checkChartPage(int width, int height);

/// Writes what `window` shows (rendered for it) to `path` as SVG, PDF or EPS by its extension,
/// through vtkGL2PSExporter. The file appears whole or not at all (written beside it, then
/// renamed). Throws std::invalid_argument for another extension and std::runtime_error when the
/// file cannot be written.
void writeVectorFile(vtkRenderWindow* window, const std::string& path);

} // namespace seastate::vis
