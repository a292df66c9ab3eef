#pragma once
// Large buffers backed by huge pages where the system gives them on request
// (transparent huge pages in "madvise" mode, Linux): the buffers a large
// scene's load fills once (tree nodes, corner lists, shapes) then fault
// once per 2 MiB instead of once per 4 KiB, which is much of the kernel's
// share of loading. A hint only: no effect on small buffers, elsewhere, or
// where the system refuses.
#include <cstddef>
#include <vector>

namespace rrrt::geometry {

/// Advises the whole 2 MiB pages inside [data, data + bytes).
void advise_huge_pages(const void* data, std::size_t bytes);

/// v.reserve(n), the new storage advised before anything is written to it.
template <class T>
void reserve_huge(std::vector<T>& v, std::size_t n) {
  if (n <= v.capacity()) return;
  v.reserve(n);
  advise_huge_pages(v.data(), n * sizeof(T));
}

/// For its lifetime, the heap serves chunks up to glibc's largest mmap
/// threshold and keeps a free stretch of at least `bytes` at its top, advised
/// for huge pages: a parser that builds a document of many small nodes
/// (assimp's COLLADA import) then faults once per 2 MiB instead of once per
/// 4 KiB. On leaving, glibc's default thresholds come back and the stretch
/// left unused returns to the system at the next free. glibc on Linux only,
/// and a hint only: elsewhere, for less than 4 MiB, or where the system
/// refuses, nothing changes.
class HugeHeapScope {
 public:
  explicit HugeHeapScope(std::size_t bytes);
  ~HugeHeapScope();
  HugeHeapScope(const HugeHeapScope&) = delete;
  HugeHeapScope& operator=(const HugeHeapScope&) = delete;

 private:
  bool active_ = false;
};

}  // namespace rrrt::geometry
