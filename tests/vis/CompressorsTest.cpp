// Tests that the export's zlib blocks (written by libdeflate) are zlib streams VTK's own
// compressor, which readers use, decompresses to the same bytes, at every level; and that the
// compressors name VTK's classes, which readers instantiate from a file's `compressor` attribute.
#include "export/vtkCheckedCompressors.h"

#include <gtest/gtest.h>
#include <vtkNew.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

namespace {

/// A block like an exported one: float32 values of a smooth field with some noise in the low bits.
std::vector<unsigned char> floatBlock(std::size_t values) {
    std::vector<float> field(values);
    for (std::size_t i = 0; i < values; ++i) {
        const auto x = static_cast<double>(i);
        field[i] = static_cast<float>(std::sin(0.01 * x) + 1e-4 * std::cos(7.3 * x));
    }
    std::vector<unsigned char> bytes(values * sizeof(float));
    std::memcpy(bytes.data(), field.data(), bytes.size());
    return bytes;
}

std::vector<unsigned char> roundTrip(vtkDataCompressor& writer, vtkDataCompressor& reader,
                                     const std::vector<unsigned char>& block) {
    vtkUnsignedCharArray* compressed = writer.Compress(block.data(), block.size());
    EXPECT_NE(compressed, nullptr);
    if (compressed == nullptr) {
        return {};
    }
    std::vector<unsigned char> back(block.size());
    const size_t size = reader.Uncompress(compressed->GetPointer(0),
                                          static_cast<size_t>(compressed->GetNumberOfTuples()),
                                          back.data(), back.size());
    compressed->Delete();
    EXPECT_EQ(size, block.size());
    return back;
}

TEST(Compressors, DeflateBlocksDecompressWithVtksZlibAtEveryLevel) {
    const std::vector<unsigned char> block = floatBlock(8192); // VTK's default block: 32 KiB
    vtkNew<vtkDeflateZLibDataCompressor> writer;
    vtkNew<vtkZLibDataCompressor> reader;
    for (int level = 1; level <= 9; ++level) {
        writer->SetCompressionLevel(level);
        EXPECT_EQ(writer->GetCompressionLevel(), level);
        EXPECT_EQ(roundTrip(*writer, *reader, block), block) << "level " << level;
    }
}

TEST(Compressors, IncompressibleAndTinyBlocksFitTheBound) {
    std::vector<unsigned char> noise(100000);
    unsigned state = 12345U;
    for (unsigned char& byte : noise) {
        state = state * 1103515245U + 12345U;
        byte = static_cast<unsigned char>(state >> 24U);
    }
    vtkNew<vtkDeflateZLibDataCompressor> writer;
    vtkNew<vtkZLibDataCompressor> reader;
    EXPECT_GE(writer->GetMaximumCompressionSpace(noise.size()), noise.size());
    EXPECT_EQ(roundTrip(*writer, *reader, noise), noise);
    const std::vector<unsigned char> one{42};
    EXPECT_EQ(roundTrip(*writer, *reader, one), one);
}

TEST(Compressors, Lz4BlocksDecompressWithVtksLz4) {
    const std::vector<unsigned char> block = floatBlock(8192);
    vtkNew<vtkCheckedLZ4DataCompressor> writer;
    vtkNew<vtkLZ4DataCompressor> reader;
    EXPECT_EQ(roundTrip(*writer, *reader, block), block);
}

TEST(Compressors, NameVtksClasses) {
    vtkNew<vtkDeflateZLibDataCompressor> zlib;
    vtkNew<vtkCheckedLZ4DataCompressor> lz4;
    EXPECT_STREQ(zlib->GetClassName(), "vtkZLibDataCompressor");
    EXPECT_STREQ(lz4->GetClassName(), "vtkLZ4DataCompressor");
}

} // namespace
