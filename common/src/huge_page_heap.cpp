// huge_page_heap.hpp: glibc's mallopt and Linux's madvise.
#include "tres/common/huge_page_heap.hpp"

#include <malloc.h>
#include <sys/mman.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <cstring>

namespace tres {
namespace {

constexpr std::size_t kHuge = std::size_t{2} << 20;  // x86-64's transparent huge page

/// The blocks left allocated below huge-page boundaries, each holding the one kept before it: so
/// they stay reachable from here, and a leak checker (the sanitizer build's) does not count them.
std::atomic<void*> g_kept{nullptr};

void keep(void* block) {
  if (block == nullptr) return;
  void* previous = g_kept.load();
  do {
    std::memcpy(block, &previous, sizeof previous);
  } while (!g_kept.compare_exchange_weak(previous, block));
}

}  // namespace

void advise_huge_pages(void* begin, std::size_t bytes) {
  const auto at = reinterpret_cast<std::uintptr_t>(begin);
  const std::uintptr_t first = (at + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t last = (at + bytes) & ~(kHuge - 1);
  if (last > first) (void)madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
}

void prepare_heap_for(std::size_t bytes) {
  constexpr int kLargestFromHeap = 32 << 20;  // glibc's ceiling for M_MMAP_THRESHOLD on 64-bit
  // Each block must stay below the ceiling, or glibc maps it on its own and unmaps it when freed.
  if (bytes < 2 * kHuge || bytes > static_cast<std::size_t>(kLargestFromHeap) - 2 * kHuge) return;
  (void)mallopt(M_MMAP_THRESHOLD, kLargestFromHeap);
  (void)mallopt(M_TRIM_THRESHOLD, 4 * kLargestFromHeap);
  // What malloc hands out next starts at the heap's top, and the part of a 2 MB frame below the
  // first boundary above it can only have small pages (the frame's lower part is in use). So a
  // block reaching up to that boundary is left allocated: never written beyond its header, it is
  // address space, not memory. (The probe is larger than anything the bins are likely to hold,
  // so it comes from the top.)
  // Once per thread (its arena): later calls find the heap's top above the first boundary
  // already, and a pad each time the renderer's framebuffer changes size would add up.
  constexpr std::size_t kProbe = std::size_t{128} << 10;
  thread_local bool padded = false;
  if (void* probe = padded ? nullptr : std::malloc(kProbe)) {
    padded = true;
    const auto top = reinterpret_cast<std::uintptr_t>(probe);
    std::free(probe);
    const std::size_t gap = ((top + kHuge - 1) & ~(kHuge - 1)) - top;
    if (gap > kProbe) keep(std::malloc(gap - 2 * sizeof(std::size_t)));
  }
  // Two blocks, each within that ceiling (say a framebuffer's, and as much again for the first
  // draw). Each is advised on its own, so nothing depends on where malloc put them.
  const std::array<std::size_t, 2> sizes = {bytes + kHuge, bytes};
  std::array<void*, 2> blocks{};
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    blocks[i] = std::malloc(sizes[i]);
    if (blocks[i] == nullptr) break;
    advise_huge_pages(blocks[i], sizes[i]);
  }
  // Back to the heap's top, the later block first: what is allocated next is carved from it.
  for (auto it = blocks.rbegin(); it != blocks.rend(); ++it) std::free(*it);
}

}  // namespace tres
