// The allocator settings of seastate-gui (glibc's mallopt).
#include <seastate/app/gui/window/HeapSettings.h>

#if __has_include(<malloc.h>)
#include <malloc.h>
#endif

namespace seastate::app {

namespace {
/// Free memory kept at the heap's top before any of it goes back to the kernel, and the slack
/// added whenever the heap grows: several frames' worth of vertex buffers (a 41 473-vertex
/// surface with its arrays is about 2 MB per copy).
constexpr int kTrimThresholdBytes = 256 << 20;
constexpr int kTopPadBytes = 64 << 20;
} // namespace

void keepFreedHeapForReuse() {
#if defined(M_TRIM_THRESHOLD) && defined(M_TOP_PAD) // glibc's
    // Setting either value also turns off glibc's sliding thresholds, so the choice holds.
    mallopt(M_TRIM_THRESHOLD, kTrimThresholdBytes);
    mallopt(M_TOP_PAD, kTopPadBytes);
#endif
}

} // namespace seastate::app
