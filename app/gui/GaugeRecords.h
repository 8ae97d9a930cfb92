// The GUI's wave gauges are those of the session's record (core/GaugeRecords.h).
#pragma once

#include <seastate/core/GaugeRecords.h>

namespace seastate::app {

using GaugeRecord = core::GaugeRecord;
using GaugeRecords = core::GaugeRecords;

} // namespace seastate::app
