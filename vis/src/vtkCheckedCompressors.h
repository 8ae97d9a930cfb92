// VTK's zlib and LZ4 compressors with the check VTK 9.1 leaves out: when a block cannot be
// compressed (zlib cannot allocate its state, or vtkDataCompressor::Compress could not allocate the
// output buffer), Compress returns a null array and vtkXMLWriter::WriteCompressionBlock reads
// through it (a segmentation fault under an address-space limit). These compressors throw
// std::bad_alloc instead: with an output buffer of the maximum compressed size, memory is the only
// reason left for a block to fail. PolyDataFile turns it into "out of memory" with no temporary
// left behind.
#pragma once

#include <vtkLZ4DataCompressor.h>
#include <vtkZLibDataCompressor.h>

// No vtkTypeMacro: the class name VTK writes into a file's `compressor` attribute, and which a
// reader instantiates, stays that of VTK's own compressor.
class vtkCheckedZLibDataCompressor : public vtkZLibDataCompressor {
public:
    using Superclass = vtkZLibDataCompressor;
    static vtkCheckedZLibDataCompressor* New();
    vtkCheckedZLibDataCompressor(const vtkCheckedZLibDataCompressor&) = delete;
    void operator=(const vtkCheckedZLibDataCompressor&) = delete;

protected:
    vtkCheckedZLibDataCompressor() = default;
    ~vtkCheckedZLibDataCompressor() override = default;
    /// Throws std::bad_alloc when `compressedData` is null or the block could not be compressed.
    size_t CompressBuffer(unsigned char const* uncompressedData, size_t uncompressedSize,
                          unsigned char* compressedData, size_t compressionSpace) override;
};

class vtkCheckedLZ4DataCompressor : public vtkLZ4DataCompressor {
public:
    using Superclass = vtkLZ4DataCompressor;
    static vtkCheckedLZ4DataCompressor* New();
    vtkCheckedLZ4DataCompressor(const vtkCheckedLZ4DataCompressor&) = delete;
    void operator=(const vtkCheckedLZ4DataCompressor&) = delete;

protected:
    vtkCheckedLZ4DataCompressor() = default;
    ~vtkCheckedLZ4DataCompressor() override = default;
    /// Throws std::bad_alloc when `compressedData` is null or the block could not be compressed.
    size_t CompressBuffer(unsigned char const* uncompressedData, size_t uncompressedSize,
                          unsigned char* compressedData, size_t compressionSpace) override;
};
