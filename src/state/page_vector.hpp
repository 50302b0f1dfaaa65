// A vector of trivially copyable elements on pages of its own (an anonymous
// mapping) that grows and shrinks by remapping them (mremap): what it holds
// is never copied, and pages it already holds are never touched again.
// The store of open contacts is one (state/pair_list.hpp): 128 B a
// contact, 285 MB at 10^6 spheres, where std::vector's copy into fresh
// pages cost a list rebuild 0.4-0.6 s each time a loosening bed gave
// memory back, four rebuilds' worth (docs/performance.md, "The store's
// trim").
#pragma once
#include <algorithm>
#include <cstddef>
#include <new>
#include <type_traits>
#include <utility>

namespace drumdem {

namespace pages {
size_t round_up(size_t bytes);                             // to whole pages
void* map(size_t bytes);                                   // fresh zero pages; std::bad_alloc if refused
void* remap(void* p, size_t old_bytes, size_t new_bytes);  // keeps the contents; may move them
void unmap(void* p, size_t bytes);
}  // namespace pages

template <class T>
class PageVector {
  static_assert(std::is_trivially_copyable_v<T> && std::is_default_constructible_v<T>);
  static_assert(alignof(T) <= 4096, "pages are 4096-B aligned");

 public:
  using value_type = T;

  PageVector() = default;
  PageVector(const PageVector& o) {
    reserve(o.size_);
    std::copy(o.begin(), o.end(), data_);
    size_ = o.size_;
  }
  PageVector(PageVector&& o) noexcept { swap(o); }
  PageVector& operator=(const PageVector& o) {
    if (this != &o) {
      size_ = 0;
      reserve(o.size_);
      std::copy(o.begin(), o.end(), data_);
      size_ = o.size_;
    }
    return *this;
  }
  PageVector& operator=(PageVector&& o) noexcept {
    swap(o);
    return *this;
  }
  ~PageVector() {
    if (data_ != nullptr) pages::unmap(data_, bytes_);
  }

  size_t size() const { return size_; }
  size_t capacity() const { return bytes_ / sizeof(T); }
  bool empty() const { return size_ == 0; }
  T* data() { return data_; }
  const T* data() const { return data_; }
  T& operator[](size_t k) { return data_[k]; }
  const T& operator[](size_t k) const { return data_[k]; }
  T* begin() { return data_; }
  T* end() { return data_ + size_; }
  const T* begin() const { return data_; }
  const T* end() const { return data_ + size_; }

  // Capacity for at least n elements (whole pages), the contents kept.
  void reserve(size_t n) {
    if (n > capacity()) remap_to(n);
  }
  // New elements are value-initialized, as std::vector's.
  void resize(size_t n) {
    reserve(n);
    for (size_t k = size_; k < n; ++k) new (data_ + k) T{};
    size_ = n;
  }
  void assign(size_t n, const T& value) {
    size_ = 0;
    reserve(n);
    std::fill(data_, data_ + n, value);
    size_ = n;
  }
  void clear() { size_ = 0; }
  // Capacity down to the pages that hold max(n, size()) elements, in place:
  // the pages beyond go back to the system; nothing is copied.
  void shrink_to(size_t n) {
    n = std::max(n, size_);
    if (n == 0) {
      if (data_ != nullptr) pages::unmap(data_, bytes_);
      data_ = nullptr;
      bytes_ = 0;
    } else if (pages::round_up(n * sizeof(T)) < bytes_) {
      remap_to(n);
    }
  }
  void swap(PageVector& o) noexcept {
    std::swap(data_, o.data_);
    std::swap(size_, o.size_);
    std::swap(bytes_, o.bytes_);
  }

 private:
  void remap_to(size_t n) {
    const size_t b = pages::round_up(n * sizeof(T));
    data_ = static_cast<T*>(data_ != nullptr ? pages::remap(data_, bytes_, b) : pages::map(b));
    bytes_ = b;
  }
  T* data_ = nullptr;
  size_t size_ = 0;
  size_t bytes_ = 0;  // of the mapping: whole pages
};

}  // namespace drumdem
