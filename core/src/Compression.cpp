// Names of the export compressions.
#include <seastate/core/Compression.h>

#include <stdexcept>

namespace seastate::core {

std::string toString(Compression compression) {
    switch (compression) {
    case Compression::Zlib:
        return "zlib";
    case Compression::Lz4:
        return "lz4";
    case Compression::None:
        return "none";
    }
    return "zlib";
}

Compression parseCompression(const std::string& name) {
    if (name == "zlib") {
        return Compression::Zlib;
    }
    if (name == "lz4") {
        return Compression::Lz4;
    }
    if (name == "none") {
        return Compression::None;
    }
    throw std::invalid_argument("compression must be zlib, lz4 or none (got " + name + ")");
}

} // namespace seastate::core
