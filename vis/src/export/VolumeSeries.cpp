// Writes the kinematics volume series: vtkStructuredGrid frames in inline binary mode (ParaView
// 5.11 on Debian 12 cannot read appended data, DESIGN.md section 7) and their .pvd index.
#include "export/OutputFolder.h"
#include "export/PvdSeries.h"
#include "export/vtkCheckedCompressors.h"

#include <seastate/core/common/Quoted.h>
#include <seastate/vis/export/ExportWriter.h>
#include <seastate/vis/export/VolumeSeries.h>
#include <seastate/vis/export/WriteError.h>

#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStructuredGrid.h>
#include <vtkXMLStructuredGridWriter.h>

#include <cstdio>
#include <optional>
#include <regex>
#include <system_error>
#include <vector>

namespace seastate::vis {

namespace {

constexpr const char* kIndexName = "volume.pvd";

/// volume.pvd, volume_NNNNNN.vts (six digits, or seven to eight without a leading zero, as
/// volumeFrameName makes them) and their temporaries: the only files force removes.
bool isVolumeFile(const std::string& name) {
    static const std::regex pattern(
        R"((volume\.pvd|volume_([0-9]{6}|[1-9][0-9]{6,7})\.vts)(\.[A-Za-z0-9]{6})?(\.tmp)?)");
    return std::regex_match(name, pattern);
}

vtkNew<vtkFloatArray> floatArray(const char* name, int components,
                                 const std::vector<double>& values) {
    vtkNew<vtkFloatArray> array;
    array->SetName(name);
    array->SetNumberOfComponents(components);
    array->SetNumberOfTuples(static_cast<vtkIdType>(values.size() / components));
    for (std::size_t i = 0; i < values.size(); ++i) {
        array->SetValue(static_cast<vtkIdType>(i), static_cast<float>(values[i]));
    }
    return array;
}

} // namespace

std::string volumeFrameName(std::size_t index) {
    char name[32];
    std::snprintf(name, sizeof name, "volume_%06zu.vts", index);
    return name;
}

void checkVolumeFolder(const VolumeSeriesOptions& options) {
    if (!detail::folderExists(options.directory)) {
        return;
    }
    const detail::OutputFolder folder(options.directory);
    (void)detail::earlierFiles(folder, options.force, isVolumeFile);
}

struct VolumeSeriesWriter::Impl {
    explicit Impl(const VolumeSeriesOptions& o) : options(o), folder(o.directory) {}
    VolumeSeriesOptions options;
    detail::OutputFolder folder;
    std::optional<detail::PvdSeries> index;
    vtkNew<vtkXMLStructuredGridWriter> writer;
};

VolumeSeriesWriter::VolumeSeriesWriter(const VolumeSeriesOptions& options) {
    detail::createFolder(options.directory);
    m_impl = std::make_unique<Impl>(options);
    Impl& d = *m_impl;
    const std::vector<std::string> earlier =
        detail::earlierFiles(d.folder, options.force, isVolumeFile);
    d.index.emplace(d.folder, kIndexName);
    d.index->write(options.durable);
    for (const std::string& name : earlier) {
        if (name != kIndexName) {
            d.folder.remove(name);
        }
    }
    d.writer->SetDataModeToBinary();
    d.writer->SetHeaderTypeToUInt32();
    switch (options.compression) {
    case Compression::Zlib:
        d.writer->SetCompressor(vtkNew<vtkDeflateZLibDataCompressor>());
        break;
    case Compression::Lz4:
        d.writer->SetCompressor(vtkNew<vtkCheckedLZ4DataCompressor>());
        break;
    case Compression::None:
        d.writer->SetCompressorTypeToNone();
        break;
    }
    d.writer->SetCompressionLevel(options.compressionLevel);
    d.writer->WriteToOutputStringOn();
    if (options.durable) {
        d.folder.syncEntries();
    }
}

VolumeSeriesWriter::~VolumeSeriesWriter() = default;

std::size_t VolumeSeriesWriter::frameCount() const {
    return m_impl->index->size();
}

void VolumeSeriesWriter::writeFrame(double time, const core::VolumeFrame& frame) {
    Impl& d = *m_impl;
    vtkNew<vtkStructuredGrid> grid;
    grid->SetDimensions(frame.pointsX, frame.pointsY, frame.pointsZ);
    vtkNew<vtkPoints> points;
    points->SetDataTypeToFloat();
    const auto n = static_cast<vtkIdType>(frame.positions.size() / 3);
    points->SetNumberOfPoints(n);
    for (vtkIdType i = 0; i < n; ++i) {
        const auto p = static_cast<std::size_t>(i) * 3;
        points->SetPoint(i, frame.positions[p], frame.positions[p + 1], frame.positions[p + 2]);
    }
    grid->SetPoints(points);
    grid->GetPointData()->AddArray(floatArray("Velocity", 3, frame.velocity));
    grid->GetPointData()->AddArray(floatArray("Acceleration", 3, frame.acceleration));
    grid->GetPointData()->AddArray(floatArray("DynamicPressure", 1, frame.pressure));
    grid->GetPointData()->SetActiveVectors("Velocity");
    grid->GetPointData()->SetActiveScalars("DynamicPressure");
    for (const char* field : {"Time", "TimeValue"}) { // TimeValue: VTK readers' time step
        vtkNew<vtkDoubleArray> value;
        value->SetName(field);
        value->InsertNextValue(time);
        grid->GetFieldData()->AddArray(value);
    }

    const std::string name = volumeFrameName(frameCount());
    d.writer->SetInputData(grid);
    const int ok = d.writer->Write();
    d.writer->SetInputData(nullptr);
    if (ok != 1 || d.writer->GetErrorCode() != vtkErrorCode::NoError) {
        throw WriteError(
            "cannot write " + d.folder.describe(name) + ": " +
            vtkErrorCode::GetStringFromErrorCode(static_cast<int>(d.writer->GetErrorCode())));
    }
    d.folder.writeAtomically(name, d.writer->GetOutputString(), d.options.durable);
    d.index->add(time, name);
    try {
        d.index->write(d.options.durable);
    } catch (const WriteError&) {
        d.index->removeLast();
        d.folder.removeQuietly(name);
        throw;
    }
}

} // namespace seastate::vis
