// Writes vtkPolyData to .vtp files (inline binary, compressed) through a temporary name.
#pragma once

#include "export/FileStreamBuf.h"
#include "export/vtkBufferedBase64OutputStream.h"

#include <seastate/vis/export/Compression.h>

#include <vtkNew.h>

#include <string>

class vtkPolyData;

namespace seastate::vis::detail {

class OutputFolder;

/// A reusable vtkXMLPolyDataWriter in inline binary mode (not appended: ParaView 5.11 on Debian 12
/// cannot read appended data, DESIGN.md section 7) whose errors become WriteError exceptions.
class PolyDataFile {
public:
    PolyDataFile(Compression compression, int level);
    /// Writes `data` to the file `name` in `folder` via a temporary (fsync when `durable`, then
    /// rename). Throws WriteError naming the file and the reason; the temporary is removed then.
    void write(vtkPolyData* data, const OutputFolder& folder, const std::string& name,
               bool durable);

private:
    vtkNew<vtkStreamablePolyDataWriter> m_writer;
    std::string m_error; // message of VTK's last ErrorEvent
    FileStreamBuf m_file;
};

} // namespace seastate::vis::detail
