// Block compression of the binary data in exported VTK XML files.
#pragma once

#include <string>

namespace seastate::core {

/// Compression of inline-binary VTK XML data blocks (ParaView 5.11 reads all three).
enum class Compression {
    Zlib, ///< smallest files, slowest
    Lz4,  ///< fast, somewhat larger files
    None, ///< raw (base64) blocks
};

/// "zlib" / "lz4" / "none".
std::string toString(Compression compression);
/// The inverse of toString; throws std::invalid_argument for any other name.
Compression parseCompression(const std::string& name);

} // namespace seastate::core
