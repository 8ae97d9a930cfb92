// Names of the export compressions.
#include <seastate/vis/Compression.h>

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace seastate::vis {

Compression parseCompression(const std::string& name) {
    std::string key = name;
    std::transform(key.begin(), key.end(), key.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (key == "zlib") {
        return Compression::Zlib;
    }
    if (key == "lz4") {
        return Compression::Lz4;
    }
    if (key == "none") {
        return Compression::None;
    }
    throw std::invalid_argument("compression: '" + name + "' is not one of zlib, lz4, none");
}

std::string compressionName(Compression compression) {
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

} // namespace seastate::vis
