// The block compressors of SeaState's exports, in VTK's vtkDataCompressor interface:
// - zlib format written by libdeflate (several times faster than zlib at the same level, and
//   smaller), read back by any VTK or ParaView through vtkZLibDataCompressor;
// - VTK's LZ4 compressor with the check VTK 9.1 leaves out.
// VTK's XML writer does not check a block's compression: when vtkDataCompressor::Compress fails
// (zlib could not allocate its state, or the output buffer could not be allocated) it returns a
// null array and vtkXMLWriter::WriteCompressionBlock reads through it (a segmentation fault under
// an address-space limit). These compressors throw std::bad_alloc instead: with an output buffer
// of the maximum compressed size, memory is the only reason left for a block to fail. PolyDataFile
// turns it into "out of memory" with no temporary left behind.
#pragma once

#include <vtkLZ4DataCompressor.h>
#include <vtkZLibDataCompressor.h>

struct libdeflate_compressor;

// No vtkTypeMacro: the class name VTK writes into a file's `compressor` attribute, and which a
// reader instantiates, stays that of VTK's own compressor.

/// zlib-format blocks (RFC 1950) from libdeflate at the writer's compression level (1 to 9).
/// Not for concurrent use: one per writer, as vtkXMLWriter has.
class vtkDeflateZLibDataCompressor : public vtkZLibDataCompressor {
public:
    using Superclass = vtkZLibDataCompressor;
    static vtkDeflateZLibDataCompressor* New();
    vtkDeflateZLibDataCompressor(const vtkDeflateZLibDataCompressor&) = delete;
    void operator=(const vtkDeflateZLibDataCompressor&) = delete;

    /// libdeflate's bound for this level (a little above zlib's compressBound).
    size_t GetMaximumCompressionSpace(size_t size) override;

protected:
    vtkDeflateZLibDataCompressor() = default;
    ~vtkDeflateZLibDataCompressor() override;
    /// Throws std::bad_alloc when `compressedData` is null or the block could not be compressed.
    size_t CompressBuffer(unsigned char const* uncompressedData, size_t uncompressedSize,
                          unsigned char* compressedData, size_t compressionSpace) override;

private:
    /// The libdeflate compressor of the current level, made on first use; throws std::bad_alloc.
    libdeflate_compressor* compressor();

    libdeflate_compressor* m_compressor = nullptr;
    int m_level = 0; ///< the level m_compressor was made for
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
