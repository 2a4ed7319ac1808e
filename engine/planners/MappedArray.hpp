// MappedArray: a large array of trivial values in anonymous memory of its own, for the subset
// DP's dense layers (SubsetDpLayer; paper Sec. IV-B, "dense arrays indexed by combinatorial
// rank"). Why not a std::vector: a layer is up to C(n, n/2) entries (155 million at n = 30) read
// at scattered ranks, and
//  - the pages come zeroed from the kernel, so nothing writes them before the DP does (a vector
//    value-initialises every element);
//  - the mapping asks for transparent huge pages (madvise: the kernel setting "madvise" grants
//    them only to mappings that ask), so a layer costs one page fault and one TLB entry per 2 MiB
//    instead of per 4 KiB;
//  - resize() moves the mapping (mremap) instead of copying, so one layer's buffer can be reused
//    for the next-but-one layer: only pages beyond it are fresh, and no more memory is held than
//    the new size needs.
#pragma once
#ifndef _GNU_SOURCE
#define _GNU_SOURCE  // mremap
#endif
#include <sys/mman.h>

#include <cstddef>
#include <new>
#include <type_traits>
#include <utility>

namespace mrcr {

template <class T>
class MappedArray {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);

 public:
  MappedArray() = default;
  explicit MappedArray(std::size_t size) : size_(size) {
    if (size == 0) return;
    void* p = mmap(nullptr, bytes(size), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    (void)madvise(p, bytes(size), MADV_HUGEPAGE);  // a hint: without huge pages it still works
    data_ = static_cast<T*>(p);
  }
  ~MappedArray() { release(); }
  MappedArray(MappedArray&& o) noexcept : data_(std::exchange(o.data_, nullptr)), size_(std::exchange(o.size_, 0)) {}
  MappedArray& operator=(MappedArray&& o) noexcept {
    if (this != &o) {
      release();
      data_ = std::exchange(o.data_, nullptr);
      size_ = std::exchange(o.size_, 0);
    }
    return *this;
  }
  MappedArray(const MappedArray&) = delete;
  MappedArray& operator=(const MappedArray&) = delete;

  T* data() { return data_; }
  const T* data() const { return data_; }
  std::size_t size() const { return size_; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }

  // Keeps the first min(size, size()) elements; new ones are zero. In place or by moving the
  // mapping (mremap), never by copying.
  void resize(std::size_t size) {
    if (size == 0 || !data_) {
      *this = MappedArray(size);
      return;
    }
    if (bytes(size) != bytes(size_)) {
      void* p = mremap(data_, bytes(size_), bytes(size), MREMAP_MAYMOVE);
      if (p == MAP_FAILED) throw std::bad_alloc();
      data_ = static_cast<T*>(p);
    }
    size_ = size;
  }

 private:
  // Whole pages: the length mmap gives and munmap and mremap need.
  static std::size_t bytes(std::size_t size) {
    constexpr std::size_t page = 4096;
    return (size * sizeof(T) + page - 1) / page * page;
  }
  void release() {
    if (data_) munmap(data_, bytes(size_));
    data_ = nullptr;
    size_ = 0;
  }

  T* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace mrcr
