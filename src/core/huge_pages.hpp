// Scratch arrays on transparent huge pages. A list rebuild's workspace is
// allocated and freed each rebuild; from some 10^6 particles its arrays are
// tens of MB, which glibc maps fresh from the kernel every time, so each
// rebuild first-touches them page by page: ~12,000 faults of 4 KB at 10^6,
// costly in a virtual machine (a quarter of the rebuild measured here,
// docs/performance.md). Advised as huge pages, the same arrays fault once
// per 2 MB. Below 4 MB (glibc reuses freed memory of that size) and where
// the kernel has huge pages off, this is plain operator new.
#pragma once
#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

namespace drumdem {

template <class T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr size_t kHugePage = size_t{2} << 20;  // x86-64 and arm64 with 4 KB base pages
  static constexpr size_t kFrom = size_t{4} << 20;

  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) {}  // NOLINT: rebinding, as std::allocator

  T* allocate(size_t n) {
    const size_t bytes = n * sizeof(T);
    if (bytes < kFrom) return static_cast<T*>(::operator new(bytes, std::align_val_t{alignof(T)}));
    const size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    void* p = std::aligned_alloc(kHugePage, rounded);
    if (p == nullptr) throw std::bad_alloc();
    madvise(p, rounded, MADV_HUGEPAGE);  // advice only: ignored where huge pages are off
    return static_cast<T*>(p);
  }
  void deallocate(T* p, size_t n) noexcept {
    if (n * sizeof(T) < kFrom)
      ::operator delete(p, std::align_val_t{alignof(T)});
    else
      std::free(p);
  }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept {
    return true;
  }
};

template <class T>
using HugePageVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace drumdem
