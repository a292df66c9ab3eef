#include "geometry/huge_pages.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>

#if defined(__linux__)
#include <sys/mman.h>
#endif
#if defined(__linux__) && defined(__GLIBC__)
#include <malloc.h>
#include <unistd.h>
#define RRRT_GLIBC_HEAP 1
#endif

namespace rrrt::geometry {

void advise_huge_pages(const void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{1} << 21;
  if (bytes < 2 * kHuge) return;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

#if RRRT_GLIBC_HEAP && defined(MADV_HUGEPAGE)
namespace {
// glibc's defaults (malloc.c): 128 KiB for the mmap and trim thresholds and
// the top pad, and at most 32 MiB for the mmap threshold on 64-bit.
constexpr int kDefaultThreshold = 128 * 1024;
constexpr std::size_t kLargestMmapThreshold = std::size_t{32} << 20;
constexpr std::size_t kLargestReserve = std::size_t{512} << 20;
}  // namespace

HugeHeapScope::HugeHeapScope(std::size_t bytes) {
  bytes = std::min(bytes, kLargestReserve);
  if (bytes < (std::size_t{4} << 20)) return;
  // A request larger than all free heap memory can only come from the top,
  // which then grows by the request plus the top pad; a request glibc would
  // map on its own would not grow the heap.
  const std::size_t probe_bytes = mallinfo2().fordblks + 4096;
  if (probe_bytes >= kLargestMmapThreshold) return;
  mallopt(M_MMAP_THRESHOLD, static_cast<int>(kLargestMmapThreshold));
  mallopt(M_TRIM_THRESHOLD, static_cast<int>(bytes + (std::size_t{4} << 20)));
  mallopt(M_TOP_PAD, static_cast<int>(bytes));
  const auto before = reinterpret_cast<std::uintptr_t>(::sbrk(0));
  void* volatile probe = std::malloc(probe_bytes);  // volatile: the pair is not elided
  std::free(probe);
  mallopt(M_TOP_PAD, kDefaultThreshold);
  const auto after = reinterpret_cast<std::uintptr_t>(::sbrk(0));
  if (after > before) advise_huge_pages(reinterpret_cast<const void*>(before), after - before);
  active_ = true;
}

// The defaults come back as fixed values: once set, glibc no longer adapts
// its thresholds to the sizes a program frees.
HugeHeapScope::~HugeHeapScope() {
  if (!active_) return;
  mallopt(M_MMAP_THRESHOLD, kDefaultThreshold);
  mallopt(M_TRIM_THRESHOLD, kDefaultThreshold);
}
#else
HugeHeapScope::HugeHeapScope(std::size_t) {}
HugeHeapScope::~HugeHeapScope() = default;
#endif

}  // namespace rrrt::geometry
