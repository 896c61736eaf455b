#pragma once
// Heap memory advised for transparent huge pages before a burst of allocations lands on it.
//
// On this kind of VM every fresh 4 KiB page costs a fault of several microseconds (15 MB of
// fresh memory: about 45 ms; on huge pages: about 5 ms), and a short command's memory is
// nearly all fresh: `tres run` of the static case took 900 faults, 5 ms of its 29 (main.cpp
// prepares 8 MB of the main heap before anything else). So is what Mesa and llvmpipe allocate: the context and program (6.6 MB, 1,700 faults: 35 ms of the 40 ms that
// compiling and linking the renderer's program took on FigureMaker's worker), each renderbuffer
// (zeroed at once), and the first draw's copy of the vertex buffer, the draw module's vertices
// and the scene's bins of triangles per tile (a sheet's first draw took 73 ms, the same draw
// again 15 ms). Contents and results are unchanged (malloc'd memory either way); only the
// page size.
#include <cstddef>

namespace tres {

/// Grows the calling thread's malloc heap (glibc's arena: the main heap, or a thread's own) by
/// twice `bytes` and 2 MB, advises it for huge pages and frees it again, so the allocations that
/// follow on this thread are carved from it. The first time on a thread, the heap is first taken
/// up to the next 2 MB boundary by a block that is kept (at most 2 MB of address space: the
/// memory below that boundary could not be a huge page), so that what follows starts on one. Also makes allocations up to 32 MB come from the heap
/// rather than a private mmap each, and keeps freed heap memory (both process-wide). Does
/// nothing for less than 4 MiB or more than 30 MiB; the advice is only advice. The kept heap
/// (freed memory up to 128 MB per arena is not returned to the system) is the price: a command
/// stays at its peak until it exits.
void prepare_heap_for(std::size_t bytes);

/// Advises the 2 MB-aligned interior of [begin, begin + bytes) for transparent huge pages (what
/// lies outside the first and last boundary keeps small pages). Advice only: where the kernel
/// says no, the memory is the same with small pages. Must come before the first touch.
void advise_huge_pages(void* begin, std::size_t bytes);

}  // namespace tres
