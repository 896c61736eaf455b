// huge_page_heap.hpp: glibc's mallopt and Linux's madvise.
#include "huge_page_heap.hpp"

#include <malloc.h>
#include <sys/mman.h>

#include <array>
#include <cstdint>
#include <cstdlib>

namespace tres::render::detail {

void prepare_heap_for(std::size_t bytes) {
  constexpr std::size_t kHuge = std::size_t{2} << 20;
  constexpr int kLargestFromHeap = 32 << 20;  // glibc's ceiling for M_MMAP_THRESHOLD on 64-bit
  if (bytes < 2 * kHuge || bytes > static_cast<std::size_t>(kLargestFromHeap)) return;
  (void)mallopt(M_MMAP_THRESHOLD, kLargestFromHeap);
  (void)mallopt(M_TRIM_THRESHOLD, 4 * kLargestFromHeap);
  // Two blocks, each within that ceiling (say a framebuffer's, and as much again for the first
  // draw). Each is advised on its own, so nothing depends on where malloc put them.
  const std::array<std::size_t, 2> sizes = {bytes + kHuge, bytes};
  std::array<void*, 2> blocks{};
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    blocks[i] = std::malloc(sizes[i]);
    if (blocks[i] == nullptr) break;
    const auto begin = reinterpret_cast<std::uintptr_t>(blocks[i]);
    const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1);
    const std::uintptr_t last = (begin + sizes[i]) & ~(kHuge - 1);
    if (last > first) (void)madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
  }
  // Back to the heap's top, the later block first: what is allocated next is carved from it.
  for (auto it = blocks.rbegin(); it != blocks.rend(); ++it) std::free(*it);
}

}  // namespace tres::render::detail
