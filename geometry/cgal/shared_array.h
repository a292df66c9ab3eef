#pragma once
// A read-only array that either owns its elements or views elements kept
// alive by someone else (the scene cache's mapped file). Internal to
// geometry/cgal/: the large arrays of the exact scene (tree nodes, leaf
// order, obstacle shapes) are used in place from a mapped cache file.
#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

namespace rrrt::geometry::cgal {

template <class T>
class SharedArray {
 public:
  SharedArray() = default;
  explicit SharedArray(std::vector<T> own) : own_(std::move(own)), data_(own_.data()), size_(own_.size()) {}
  /// `size` elements at `data`, valid while `keep` lives.
  static SharedArray view(const T* data, std::size_t size, std::shared_ptr<const void> keep) {
    SharedArray a;
    a.data_ = data;
    a.size_ = size;
    a.keep_ = std::move(keep);
    return a;
  }
  SharedArray(const SharedArray& o) : own_(o.own_), keep_(o.keep_), size_(o.size_) {
    data_ = keep_ ? o.data_ : own_.data();
  }
  SharedArray(SharedArray&& o) noexcept { *this = std::move(o); }
  SharedArray& operator=(const SharedArray& o) {
    if (this != &o) *this = SharedArray(o);
    return *this;
  }
  SharedArray& operator=(SharedArray&& o) noexcept {
    own_ = std::move(o.own_);
    keep_ = std::move(o.keep_);
    size_ = o.size_;
    data_ = keep_ ? o.data_ : own_.data();
    o.data_ = nullptr;
    o.size_ = 0;
    return *this;
  }

  const T& operator[](std::size_t i) const { return data_[i]; }
  const T* data() const { return data_; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const T* begin() const { return data_; }
  const T* end() const { return data_ + size_; }

 private:
  std::vector<T> own_;
  std::shared_ptr<const void> keep_;
  const T* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace rrrt::geometry::cgal
