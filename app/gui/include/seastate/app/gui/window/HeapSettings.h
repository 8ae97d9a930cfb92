// How seastate-gui asks the C library's allocator to keep freed memory.
#pragma once

namespace seastate::app {

/// Keeps the heap's freed top in the process instead of returning it to the kernel after every
/// frame. With glibc's defaults, the large buffers allocated and freed while VTK and Mesa draw a
/// frame shrink the heap and grow it again, so every frame faults tens of megabytes of fresh pages
/// back in: the 41 473-vertex view then takes about 75 ms a frame instead of 27 ms, for as long as
/// the heap's layout happens to allow the shrinking. Call it first in main(); without glibc it does
/// nothing.
void keepFreedHeapForReuse();

} // namespace seastate::app
