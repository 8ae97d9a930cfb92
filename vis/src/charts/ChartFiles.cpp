// Chart file formats and the GL2PS vector export.
#include <seastate/vis/charts/ChartFiles.h>

#include <vtkGL2PSExporter.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace seastate::vis {

std::optional<ChartFileFormat> chartFileFormat(const std::string& path) {
    const std::size_t dot = path.rfind('.');
    if (dot == std::string::npos) {
        return std::nullopt;
    }
    std::string extension = path.substr(dot + 1);
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (extension == "png") {
        return ChartFileFormat::Png;
    }
    if (extension == "csv") {
        return ChartFileFormat::Csv;
    }
    if (extension == "svg") {
        return ChartFileFormat::Svg;
    }
    if (extension == "pdf") {
        return ChartFileFormat::Pdf;
    }
    if (extension == "eps") {
        return ChartFileFormat::Eps;
    }
    return std::nullopt;
}

bool isVectorFormat(ChartFileFormat format) {
    return format == ChartFileFormat::Svg || format == ChartFileFormat::Pdf ||
           format == ChartFileFormat::Eps;
}

void checkChartPage(int width, int height) {
    if (width < kChartPageMin || width > kChartPageMax || height < kChartPageMin ||
        height > kChartPageMax) {
        throw std::invalid_argument("a chart must be " + std::to_string(kChartPageMin) + " to " +
                                    std::to_string(kChartPageMax) + " pixels wide and high, not " +
                                    std::to_string(width) + "x" + std::to_string(height));
    }
}

void writeVectorFile(vtkRenderWindow* window, const std::string& path) {
    const std::optional<ChartFileFormat> format = chartFileFormat(path);
    if (!format || !isVectorFormat(*format)) {
        throw std::invalid_argument(path + ": a vector file's name ends in .svg, .pdf or .eps");
    }
    // GL2PS appends the extension to a prefix: write "NAME.partial.EXT", then rename it.
    const std::string extension = path.substr(path.rfind('.'));
    const std::string prefix = path.substr(0, path.size() - extension.size()) + ".partial";
    const std::string partial = prefix + extension;
    vtkNew<vtkGL2PSExporter> exporter;
    exporter->SetRenderWindow(window);
    exporter->SetFilePrefix(prefix.c_str());
    if (*format == ChartFileFormat::Svg) {
        exporter->SetFileFormatToSVG();
    } else if (*format == ChartFileFormat::Pdf) {
        exporter->SetFileFormatToPDF();
    } else {
        exporter->SetFileFormatToEPS();
    }
    // VTK's OpenGL2 exporter always puts a raster of the window's background under the drawing
    // (GL2PS leaves it out of an SVG): compressed, a PDF holds it in kilobytes, not 1.6 MB. SVG
    // and EPS stay plain text (VTK would gzip them into a .gz file).
    exporter->SetCompress(*format == ChartFileFormat::Pdf);
    exporter->SetSortToOff();  // 2D charts: drawn in order, no depth sort
    exporter->TextAsPathOff(); // text stays text (searchable, editable)
    exporter->SetTitle("SeaState chart");
    exporter->Write();
    std::error_code error;
    const auto size = std::filesystem::file_size(partial, error);
    if (error || size == 0) {
        std::remove(partial.c_str());
        throw std::runtime_error(path + " could not be written");
    }
    std::filesystem::rename(partial, path, error);
    if (error) {
        std::remove(partial.c_str());
        throw std::runtime_error(path + " could not be written: " + error.message());
    }
}

} // namespace seastate::vis
