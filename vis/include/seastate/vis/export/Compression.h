// The export compressions, as the VTK layer names them: core's, so that a scenario's choice
// reaches the writers unchanged.
#pragma once

#include <seastate/core/common/Compression.h>

namespace seastate::vis {

using core::Compression;

} // namespace seastate::vis
