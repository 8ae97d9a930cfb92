// seastate-gui's allocator settings: memory freed at the heap's top stays in the process, so the
// next frame's buffers do not fault fresh pages in.
#include <seastate/app/gui/window/HeapSettings.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <vector>

#if __has_include(<malloc.h>)
#include <malloc.h>
#endif

namespace {

#if defined(M_TRIM_THRESHOLD) && defined(M_TOP_PAD)
TEST(HeapSettings, FreedMemoryAtTheTopOfTheHeapIsKept) {
    seastate::app::keepFreedHeapForReuse();
    // 24 MB in blocks below the mmap threshold, so they come from the heap, freed in reverse:
    // glibc's defaults would give the top back to the kernel at once (keepcost < 128 KB).
    constexpr std::size_t kBlock = 64 * 1024;
    constexpr std::size_t kBlocks = 384;
    std::vector<void*> blocks;
    for (std::size_t i = 0; i < kBlocks; ++i) {
        blocks.push_back(std::malloc(kBlock));
        ASSERT_NE(blocks.back(), nullptr);
    }
    for (std::size_t i = kBlocks; i-- > 0;) {
        std::free(blocks[i]);
    }
    const struct mallinfo2 info = mallinfo2();
    EXPECT_GE(info.keepcost, kBlock * kBlocks / 2) << "bytes kept at the heap's top";
}
#endif

} // namespace
