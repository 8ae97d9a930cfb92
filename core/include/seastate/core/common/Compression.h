// Block compression of the binary data in exported VTK XML files.
#pragma once

#include <seastate/core/common/Names.h>

namespace seastate::core {

/// Compression of inline-binary VTK XML data blocks (ParaView 5.11 reads all three).
enum class Compression {
    Zlib, ///< smallest files, slowest
    Lz4,  ///< fast, somewhat larger files
    None, ///< raw (base64) blocks
};

template <>
struct NameTable<Compression> {
    static constexpr const char* kWhat = "compression";
    static constexpr std::array<NamedValue<Compression>, 3> kTable{{
        {Compression::Zlib, "zlib", "zlib"},
        {Compression::Lz4, "lz4", "lz4"},
        {Compression::None, "none", "none"},
    }};
};

} // namespace seastate::core
