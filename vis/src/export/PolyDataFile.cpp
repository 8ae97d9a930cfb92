// vtkXMLPolyDataWriter set up for SeaState's export, with VTK errors turned into exceptions.
#include "export/PolyDataFile.h"

#include "export/OutputFolder.h"
#include "export/vtkCheckedCompressors.h"

#include <seastate/vis/export/WriteError.h>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkErrorCode.h>
#include <vtkPolyData.h>

#include <ostream>

namespace seastate::vis::detail {
namespace {

void captureError(vtkObject* /*caller*/, unsigned long /*event*/, void* clientData,
                  void* callData) {
    auto* message = static_cast<std::string*>(clientData);
    if (message->empty() && callData != nullptr) {
        *message = static_cast<const char*>(callData);
    }
}

} // namespace

PolyDataFile::PolyDataFile(Compression compression, int level) {
    m_writer->SetDataModeToBinary();
    vtkNew<vtkBufferedBase64OutputStream> stream; // same bytes as VTK's own, far fewer writes
    m_writer->SetDataStream(stream);
    m_writer->SetIdTypeToInt32();
    m_writer->SetHeaderTypeToUInt32();
    switch (compression) {
    case Compression::Zlib:
        m_writer->SetCompressor(vtkNew<vtkDeflateZLibDataCompressor>());
        break;
    case Compression::Lz4:
        m_writer->SetCompressor(vtkNew<vtkCheckedLZ4DataCompressor>());
        break;
    case Compression::None:
        m_writer->SetCompressorTypeToNone();
        break;
    }
    m_writer->SetCompressionLevel(level);
    // An observer keeps VTK from printing its own error text; the message goes into WriteError.
    vtkNew<vtkCallbackCommand> observer;
    observer->SetCallback(captureError);
    observer->SetClientData(&m_error);
    m_writer->AddObserver(vtkCommand::ErrorEvent, observer);
}

void PolyDataFile::write(vtkPolyData* data, const OutputFolder& folder, const std::string& name,
                         bool durable) {
    // VTK writes into our stream buffer, which records write errors instead of failing the
    // stream: VTK 9.1's inline writer frees uninitialised pointers when its own stream fails
    // (DeletePositionArrays after an OutOfDiskSpaceError). The buffer also passes the base64
    // blocks to write() without copying them.
    std::string temporary;
    m_file.open(folder.createTemporary(name, temporary));
    std::ostream stream(&m_file);
    m_error.clear();
    m_writer->SetInputData(data);
    m_writer->SetUserStream(&stream);
    int ok = 0;
    try {
        ok = m_writer->Write();
    } catch (...) { // out of memory inside VTK: no temporary may stay behind
        // The file goes first: resetting the writer's pipeline may itself run out of memory.
        (void)m_file.close(false);
        folder.removeQuietly(temporary);
        m_writer->SetUserStream(nullptr);
        m_writer->SetInputData(nullptr);
        throw;
    }
    m_writer->SetUserStream(nullptr);
    m_writer->SetInputData(nullptr);
    const int error = m_file.close(durable);
    if (ok != 1 || m_writer->GetErrorCode() != vtkErrorCode::NoError || error != 0) {
        folder.removeQuietly(temporary);
        if (error != 0) {
            throw WriteError(describeError("cannot write", folder.describe(name), error));
        }
        throw WriteError("cannot write " + folder.describe(name) + ": " +
                         (m_error.empty() ? vtkErrorCode::GetStringFromErrorCode(
                                                static_cast<int>(m_writer->GetErrorCode()))
                                          : m_error));
    }
    folder.rename(temporary, name);
}

} // namespace seastate::vis::detail
