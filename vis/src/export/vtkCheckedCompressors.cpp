#include "export/vtkCheckedCompressors.h"

#include <vtkObjectFactory.h>

#include <libdeflate.h>
#include <new>

vtkStandardNewMacro(vtkDeflateZLibDataCompressor);
vtkStandardNewMacro(vtkCheckedLZ4DataCompressor);

namespace {

/// The size of a compressed block, or std::bad_alloc when it has none (see the header).
size_t checked(size_t compressedSize) {
    if (compressedSize == 0) {
        throw std::bad_alloc();
    }
    return compressedSize;
}

} // namespace

vtkDeflateZLibDataCompressor::~vtkDeflateZLibDataCompressor() {
    libdeflate_free_compressor(m_compressor); // accepts null
}

libdeflate_compressor* vtkDeflateZLibDataCompressor::compressor() {
    // VTK starts at zlib's Z_DEFAULT_COMPRESSION (-1), which is level 6 in zlib and libdeflate.
    constexpr int kDefaultLevel = 6;
    const int level =
        CompressionLevel >= 1 && CompressionLevel <= 9 ? CompressionLevel : kDefaultLevel;
    if (m_compressor == nullptr || m_level != level) {
        libdeflate_free_compressor(m_compressor);
        m_compressor = libdeflate_alloc_compressor(level);
        m_level = level;
        if (m_compressor == nullptr) {
            throw std::bad_alloc();
        }
    }
    return m_compressor;
}

size_t vtkDeflateZLibDataCompressor::GetMaximumCompressionSpace(size_t size) {
    return libdeflate_zlib_compress_bound(compressor(), size);
}

size_t vtkDeflateZLibDataCompressor::CompressBuffer(unsigned char const* uncompressedData,
                                                    size_t uncompressedSize,
                                                    unsigned char* compressedData,
                                                    size_t compressionSpace) {
    if (compressedData == nullptr) {
        throw std::bad_alloc();
    }
    return checked(libdeflate_zlib_compress(compressor(), uncompressedData, uncompressedSize,
                                            compressedData, compressionSpace));
}

size_t vtkCheckedLZ4DataCompressor::CompressBuffer(unsigned char const* uncompressedData,
                                                   size_t uncompressedSize,
                                                   unsigned char* compressedData,
                                                   size_t compressionSpace) {
    if (compressedData == nullptr) {
        throw std::bad_alloc();
    }
    return checked(vtkLZ4DataCompressor::CompressBuffer(uncompressedData, uncompressedSize,
                                                        compressedData, compressionSpace));
}
