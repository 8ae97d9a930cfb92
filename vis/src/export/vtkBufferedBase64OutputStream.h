// A base64 vtkOutputStream that encodes into a large buffer and hands the text to the ostream in
// big writes. VTK's vtkBase64OutputStream writes every 4 output characters separately, which made
// the iostream calls the largest cost of writing a surface frame.
#pragma once

#include <vtkOutputStream.h>
#include <vtkXMLPolyDataWriter.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

/// Drop-in replacement for vtkBase64OutputStream (same output bytes: standard base64 with '='
/// padding at EndWriting), for vtkXMLWriter::SetDataStream in inline binary mode.
// VTK's type macros end without a semicolon, which clang-format misreads.
// clang-format off
class vtkBufferedBase64OutputStream : public vtkOutputStream {
public:
    static vtkBufferedBase64OutputStream* New();
    vtkTypeMacro(vtkBufferedBase64OutputStream, vtkOutputStream)
    vtkBufferedBase64OutputStream(const vtkBufferedBase64OutputStream&) = delete;
    void operator=(const vtkBufferedBase64OutputStream&) = delete;

    int StartWriting() override;
    int Write(void const* data, size_t length) override;
    int EndWriting() override;

protected:
    vtkBufferedBase64OutputStream();
    ~vtkBufferedBase64OutputStream() override = default;

private:
    bool flush();

    std::array<unsigned char, 2> m_pending{}; // input bytes not yet a full triplet
    std::size_t m_pendingCount = 0;
    std::vector<char> m_text; // encoded output not yet written
    std::size_t m_textSize = 0;
};

/// vtkXMLPolyDataWriter whose data stream can be replaced (VTK keeps SetDataStream protected) and
/// whose output string can be read without a copy.
class vtkStreamablePolyDataWriter : public vtkXMLPolyDataWriter {
public:
    static vtkStreamablePolyDataWriter* New();
    vtkTypeMacro(vtkStreamablePolyDataWriter, vtkXMLPolyDataWriter)
    vtkStreamablePolyDataWriter(const vtkStreamablePolyDataWriter&) = delete;
    void operator=(const vtkStreamablePolyDataWriter&) = delete;

    using vtkXMLWriter::SetDataStream;
    /// Writes to `stream` instead of a file (VTK rewinds it to 0 and leaves it open); null to stop.
    // NOLINTNEXTLINE(readability-identifier-naming): VTK's naming, like SetDataStream beside it
    void SetUserStream(ostream* stream) { this->Stream = stream; }

protected:
    vtkStreamablePolyDataWriter() = default;
    ~vtkStreamablePolyDataWriter() override = default;
};
// clang-format on
