#pragma once
// An allocator for the large arrays that run parallel to the neighbour lists (the lists and the
// per-pair values, hundreds of MB at a million particles): blocks of 4 MiB and more are aligned
// to 2 MiB and marked for transparent huge pages before they are first touched, so that the
// streaming pair loops do not thrash the TLB (6% at 1.2 million particles, docs/performance.md).
// Where the kernel has no transparent huge pages the advice is ignored; nothing else changes.
#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <new>

namespace sph {

template <class T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t huge_page = std::size_t{2} << 20;
  static constexpr std::size_t threshold = std::size_t{4} << 20;

  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < threshold) {
      if (void* p = std::malloc(bytes)) return static_cast<T*>(p);
      throw std::bad_alloc();
    }
    const std::size_t rounded = (bytes + huge_page - 1) / huge_page * huge_page;
    void* p = std::aligned_alloc(huge_page, rounded);
    if (!p) throw std::bad_alloc();
    madvise(p, rounded, MADV_HUGEPAGE);  // advice only: failure leaves ordinary pages
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t) noexcept { std::free(p); }

  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept {
    return true;
  }
};

}  // namespace sph
