#include "vtkCheckedCompressors.h"

#include <vtkObjectFactory.h>

#include <new>

vtkStandardNewMacro(vtkCheckedZLibDataCompressor);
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

size_t vtkCheckedZLibDataCompressor::CompressBuffer(unsigned char const* uncompressedData,
                                                    size_t uncompressedSize,
                                                    unsigned char* compressedData,
                                                    size_t compressionSpace) {
    if (compressedData == nullptr) {
        throw std::bad_alloc();
    }
    return checked(vtkZLibDataCompressor::CompressBuffer(uncompressedData, uncompressedSize,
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
