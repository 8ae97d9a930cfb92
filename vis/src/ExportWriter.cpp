// Writes the export folder frame by frame, keeping it a valid series after every step.
#include "AtomicFile.h"
#include "ComponentPoints.h"
#include "CsvAppender.h"
#include "PolyDataFile.h"
#include "PvdSeries.h"

#include <seastate/vis/ExportWriter.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <regex>
#include <system_error>

namespace seastate::vis {
namespace fs = std::filesystem;

namespace {

constexpr const char* kSpectrumHeader = "t,w,S_target,S_effective";
constexpr const char* kComponentsHeader = "t,id,w,theta,kx,kz,amplitude,target";

/// Files of a SeaState series (and their temporaries), the ones --force replaces.
bool isSeriesFile(const std::string& name) {
    static const std::regex pattern(
        R"(((surface|components)(\.pvd|_[0-9]+\.vtp)|spectrum\.csv|components\.csv)(\.tmp)?)");
    return std::regex_match(name, pattern);
}

void prepareDirectory(const ExportOptions& options) {
    const fs::path dir(options.directory);
    std::error_code error;
    const fs::file_status status = fs::status(dir, error);
    if (fs::exists(status)) {
        if (!fs::is_directory(status)) {
            throw WriteError("cannot write to " + options.directory + ": it is not a folder");
        }
        std::vector<fs::path> files;
        bool other = false;
        for (fs::directory_iterator it(dir, error), end; !error && it != end; it.increment(error)) {
            if (isSeriesFile(it->path().filename().string())) {
                files.push_back(it->path());
            } else {
                other = true;
            }
        }
        if (error) {
            throw WriteError("cannot read folder " + options.directory + ": " + error.message());
        }
        if ((other || !files.empty()) && !options.force) {
            throw DirectoryNotEmpty("output folder " + options.directory + " is not empty");
        }
        for (const fs::path& file : files) {
            if (!fs::remove(file, error) && error) {
                throw WriteError("cannot remove " + file.string() + ": " + error.message());
            }
        }
    } else if (!fs::create_directories(dir, error) && error) {
        throw WriteError("cannot create folder " + options.directory + ": " + error.message());
    }
}

/// %.12g, the precision of SeaState's other CSV output.
void appendNumber(std::string& out, double value) {
    char buffer[32];
    const int length = std::snprintf(buffer, sizeof buffer, "%.12g", value);
    out.append(buffer, static_cast<std::size_t>(length));
}

std::uint64_t fileSize(const std::string& path) {
    std::error_code error;
    const auto size = fs::file_size(path, error);
    return error ? 0 : static_cast<std::uint64_t>(size);
}

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

std::string frameFileName(const std::string& series, std::size_t index) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "_%06zu.vtp", index);
    return series + buffer;
}

struct ExportWriter::Impl {
    ExportOptions options;
    detail::PolyDataFile surfaceFile;
    detail::PolyDataFile componentFile;
    detail::PvdSeries surfaceSeries;
    detail::PvdSeries componentSeries;
    detail::ComponentPoints componentPoints;
    std::optional<detail::CsvAppender> spectrumTable;
    std::optional<detail::CsvAppender> componentTable;
    std::uint64_t frameBytes = 0;
    ExportTimings timings;
    bool finished = false;
    std::string spectrumChunk, componentChunk; // reused row buffers

    explicit Impl(const ExportOptions& o)
        : options(o), surfaceFile(o.compression, o.compressionLevel),
          componentFile(o.compression, o.compressionLevel), surfaceSeries(path("surface.pvd")),
          componentSeries(path("components.pvd")) {}

    std::string path(const std::string& name) const {
        return (fs::path(options.directory) / name).string();
    }
};

ExportWriter::ExportWriter(const ExportOptions& options) {
    prepareDirectory(options);
    m_impl = std::make_unique<Impl>(options);
    Impl& d = *m_impl;
    d.surfaceSeries.write(options.durable);
    d.componentSeries.write(options.durable);
    d.spectrumTable.emplace(d.path("spectrum.csv"), kSpectrumHeader);
    d.componentTable.emplace(d.path("components.csv"), kComponentsHeader);
    if (options.durable) {
        detail::syncDirectory(options.directory);
    }
}

ExportWriter::~ExportWriter() {
    if (m_impl && !m_impl->finished) {
        try {
            finish();
        } catch (...) { // NOLINT(bugprone-empty-catch): a destructor must not throw
        }
    }
}

void ExportWriter::writeFrame(const FrameInfo& info, const SurfacePolyData& surface,
                              const std::vector<ComponentRow>& components,
                              const std::vector<SpectrumRow>& spectrum) {
    Impl& d = *m_impl;
    if (d.finished) {
        throw WriteError("cannot write a frame to " + d.options.directory + ": export finished");
    }
    const std::size_t index = d.surfaceSeries.size();
    const std::string surfaceName = frameFileName("surface", index);
    const std::string componentName = frameFileName("components", index);
    const std::string surfacePath = d.path(surfaceName);
    const std::string componentPath = d.path(componentName);
    const bool durable = d.options.durable;

    auto start = std::chrono::steady_clock::now();
    d.surfaceFile.write(surface.polyData(), surfacePath, durable);
    d.timings.surface += secondsSince(start);
    try {
        start = std::chrono::steady_clock::now();
        d.componentPoints.update(info.time, components);
        d.componentFile.write(d.componentPoints.polyData(), componentPath, durable);
        d.timings.components += secondsSince(start);

        start = std::chrono::steady_clock::now();
        d.spectrumChunk.clear();
        for (const SpectrumRow& row : spectrum) {
            for (const double value : {info.time, row.w, row.target}) {
                appendNumber(d.spectrumChunk, value);
                d.spectrumChunk += ',';
            }
            appendNumber(d.spectrumChunk, row.effective);
            d.spectrumChunk += '\n';
        }
        d.componentChunk.clear();
        for (const ComponentRow& row : components) {
            appendNumber(d.componentChunk, info.time);
            d.componentChunk += ',' + std::to_string(row.id);
            for (const double value :
                 {row.w, row.theta, row.kx, row.kz, row.amplitude, row.target}) {
                d.componentChunk += ',';
                appendNumber(d.componentChunk, value);
            }
            d.componentChunk += '\n';
        }
        const std::uint64_t spectrumSize = d.spectrumTable->size();
        d.spectrumTable->append(d.spectrumChunk);
        try {
            d.componentTable->append(d.componentChunk);
        } catch (...) {
            d.spectrumTable->truncate(spectrumSize); // both tables end at the same frame
            throw;
        }
        d.timings.tables += secondsSince(start);

        start = std::chrono::steady_clock::now();
        d.componentSeries.add(info.time, componentName);
        d.surfaceSeries.add(info.time, surfaceName);
        try {
            d.componentSeries.write(durable);
            d.surfaceSeries.write(durable);
        } catch (...) {
            d.componentSeries.removeLast();
            d.surfaceSeries.removeLast();
            throw;
        }
        d.timings.index += secondsSince(start);
    } catch (...) {
        detail::removeQuietly(surfacePath);
        detail::removeQuietly(componentPath);
        throw;
    }
    d.frameBytes += fileSize(surfacePath) + fileSize(componentPath);
}

void ExportWriter::finish() {
    Impl& d = *m_impl;
    if (d.finished) {
        return;
    }
    d.finished = true;
    std::optional<WriteError> failure;
    for (auto* table : {&d.spectrumTable, &d.componentTable}) {
        if (table->has_value()) {
            try {
                (*table)->close(d.options.durable);
            } catch (const WriteError& error) {
                if (!failure) {
                    failure = error;
                }
            }
        }
    }
    if (d.options.durable) {
        detail::syncDirectory(d.options.directory);
    }
    if (failure) {
        throw *failure;
    }
}

std::size_t ExportWriter::frameCount() const {
    return m_impl->surfaceSeries.size();
}

std::uint64_t ExportWriter::bytesWritten() const {
    const Impl& d = *m_impl;
    std::uint64_t bytes = d.frameBytes;
    for (const auto* table : {&d.spectrumTable, &d.componentTable}) {
        if (table->has_value()) {
            bytes += (*table)->size();
        }
    }
    return bytes + fileSize(d.surfaceSeries.path()) + fileSize(d.componentSeries.path());
}

const ExportTimings& ExportWriter::timings() const {
    return m_impl->timings;
}

const std::string& ExportWriter::directory() const {
    return m_impl->options.directory;
}

} // namespace seastate::vis
