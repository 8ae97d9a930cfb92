// Tests that the buffered base64 stream writes the same bytes as VTK's own vtkBase64OutputStream.
#include "export/vtkBufferedBase64OutputStream.h"

#include <gtest/gtest.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataWriter.h>

#include <cmath>
#include <string>

namespace {

// Arrays of 1..7 bytes per tuple and odd counts give every remainder of a byte count modulo 3,
// which is where base64 padding differs.
vtkNew<vtkPolyData> sampleData(vtkIdType points) {
    vtkNew<vtkPolyData> data;
    vtkNew<vtkPoints> p;
    p->SetNumberOfPoints(points);
    for (vtkIdType i = 0; i < points; ++i) {
        const auto x = static_cast<double>(i);
        p->SetPoint(i, std::sin(0.1 * x), 0.5 * x, std::cos(0.3 * x));
    }
    data->SetPoints(p);
    for (int width = 1; width <= 7; ++width) {
        vtkNew<vtkUnsignedCharArray> bytes;
        bytes->SetName(("Bytes" + std::to_string(width)).c_str());
        bytes->SetNumberOfComponents(width);
        bytes->SetNumberOfTuples(points);
        for (vtkIdType i = 0; i < points * width; ++i) {
            bytes->SetValue(i, static_cast<unsigned char>((i * 37 + width) % 256));
        }
        data->GetPointData()->AddArray(bytes);
    }
    return data;
}

template <typename Writer>
std::string writeToString(Writer* writer, vtkPolyData* data, int compressor) {
    writer->SetInputData(data);
    writer->SetDataModeToBinary();
    writer->SetCompressorType(compressor);
    writer->SetWriteToOutputString(1);
    writer->Write();
    return writer->GetOutputString();
}

TEST(BufferedBase64, WritesTheSameFileAsVtk) {
    for (const vtkIdType points : {vtkIdType{1}, vtkIdType{2}, vtkIdType{1000}, vtkIdType{40001}}) {
        auto data = sampleData(points);
        for (const int compressor :
             {vtkXMLWriterBase::NONE, vtkXMLWriterBase::ZLIB, vtkXMLWriterBase::LZ4}) {
            vtkNew<vtkXMLPolyDataWriter> stock;
            vtkNew<vtkStreamablePolyDataWriter> buffered;
            vtkNew<vtkBufferedBase64OutputStream> stream;
            buffered->SetDataStream(stream);
            const std::string want = writeToString(stock.Get(), data, compressor);
            const std::string got = writeToString(buffered.Get(), data, compressor);
            ASSERT_GT(want.size(), 100U);
            EXPECT_EQ(got, want) << points << " points, compressor " << compressor;
        }
    }
}

} // namespace
