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

}  // namespace rrrt::geometry
