// Compression of the binary blocks in exported VTK XML files.
#pragma once

#include <string>

namespace seastate::vis {

/// Block compression of inline-binary VTK XML data (all three are read by ParaView 5.11).
enum class Compression {
    Zlib, ///< smallest files, slowest
    Lz4,  ///< fast, somewhat larger files
    None, ///< raw (base64) blocks
};

/// "zlib", "lz4" or "none" (case-insensitive). Throws std::invalid_argument otherwise.
Compression parseCompression(const std::string& name);
/// The name parseCompression accepts.
std::string compressionName(Compression compression);

} // namespace seastate::vis
