// PageBlock and PodBuffer: memory for A*'s tables and open lists straight from the kernel
// (anonymous mmap), so that
//  - it arrives zeroed: an index whose empty slot is 0 needs no fill (the fill of a doubled index
//    with ~0 was a twentieth of serial A*'s time, in memset and its page faults);
//  - a growing array moves by remapping its pages (mremap), never by copying them: std::vector's
//    doubling copied the open list and touched twice its memory at each step;
//  - large blocks ask for transparent huge pages (madvise; the kernel may decline), one fault per
//    2 MiB instead of 512: page faults were about a tenth of A*'s time per expansion, and the two
//    workers' faults contend in the kernel.
// Only for trivially copyable elements: a PodBuffer never runs constructors or destructors.
// Small blocks (under kMapFrom) use malloc, so the many tiny searches of the lns planner's windows
// pay no system call.
#pragma once
#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <new>
#include <type_traits>
#include <utility>

namespace mrcr {

namespace page_block {
inline constexpr std::size_t kMapFrom = std::size_t{1} << 20;  // bytes
inline constexpr std::size_t kHugePage = std::size_t{2} << 20;

inline void* mapZeroed(std::size_t bytes) {
  void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  if (bytes >= kHugePage) madvise(p, bytes, MADV_HUGEPAGE);  // a hint: refusal changes nothing
  return p;
}
// Zeroed bytes; small blocks from calloc, large ones mapped.
inline void* allocZeroed(std::size_t bytes) {
  if (bytes < kMapFrom) {
    void* p = std::calloc(bytes, 1);
    if (!p && bytes > 0) throw std::bad_alloc();
    return p;
  }
  return mapZeroed(bytes);
}
inline void release(void* p, std::size_t bytes) {
  if (!p) return;
  if (bytes < kMapFrom)
    std::free(p);
  else
    munmap(p, bytes);
}
// Moves a block allocated by allocZeroed(from) to `to` bytes, contents kept (the new tail zeroed).
inline void* resize(void* p, std::size_t from, std::size_t to) {
  if (!p) return allocZeroed(to);
  if (from >= kMapFrom && to >= kMapFrom) {
    void* q = mremap(p, from, to, MREMAP_MAYMOVE);
    if (q == MAP_FAILED) throw std::bad_alloc();
    if (to >= kHugePage) madvise(q, to, MADV_HUGEPAGE);
    return q;
  }
  void* q = allocZeroed(to);
  std::memcpy(q, p, std::min(from, to));
  release(p, from);
  return q;
}
}  // namespace page_block

// A zeroed array of `count` elements (A*'s state index; the subset DP's dense layers,
// SubsetDpLayer.hpp). It moves only when resized.
template <class T>
class PageBlock {
  static_assert(std::is_trivially_copyable_v<T>);

 public:
  PageBlock() = default;
  explicit PageBlock(std::size_t count)
      : data_(static_cast<T*>(page_block::allocZeroed(count * sizeof(T)))), count_(count) {}
  PageBlock(PageBlock&& o) noexcept : data_(std::exchange(o.data_, nullptr)), count_(std::exchange(o.count_, 0)) {}
  PageBlock& operator=(PageBlock&& o) noexcept {  // releases this block at once
    if (this != &o) {
      page_block::release(data_, count_ * sizeof(T));
      data_ = std::exchange(o.data_, nullptr);
      count_ = std::exchange(o.count_, 0);
    }
    return *this;
  }
  // Keeps the first min(count, size()) elements; elements on fresh pages are zero, the others
  // hold what the block last held there. A mapped block moves by remapping (mremap), never by
  // copying, so a reused buffer costs page faults only beyond its old size.
  void resize(std::size_t count) {
    data_ = static_cast<T*>(page_block::resize(data_, count_ * sizeof(T), count * sizeof(T)));
    count_ = count;
  }
  PageBlock(const PageBlock&) = delete;
  PageBlock& operator=(const PageBlock&) = delete;
  ~PageBlock() { page_block::release(data_, count_ * sizeof(T)); }

  T* data() { return data_; }
  const T* data() const { return data_; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }
  std::size_t size() const { return count_; }

 private:
  T* data_ = nullptr;
  std::size_t count_ = 0;
};

// A growable array (the open list's heap): doubles by remapping, not by copying.
template <class T>
class PodBuffer {
  static_assert(std::is_trivially_copyable_v<T>);

 public:
  PodBuffer() = default;
  PodBuffer(PodBuffer&& o) noexcept
      : data_(std::exchange(o.data_, nullptr)), size_(std::exchange(o.size_, 0)), cap_(std::exchange(o.cap_, 0)) {}
  PodBuffer& operator=(PodBuffer&&) = delete;
  PodBuffer(const PodBuffer&) = delete;
  PodBuffer& operator=(const PodBuffer&) = delete;
  ~PodBuffer() { page_block::release(data_, cap_ * sizeof(T)); }

  void push_back(const T& v) {
    if (size_ == cap_) grow();
    data_[size_++] = v;
  }
  void append(const T* v, std::size_t n) {
    while (size_ + n > cap_) grow();
    std::memcpy(data_ + size_, v, n * sizeof(T));
    size_ += n;
  }
  void pop_back() { --size_; }
  void clear() { size_ = 0; }
  void resize(std::size_t n) {  // new elements are left as they are (zero, or what was there)
    while (n > cap_) grow();
    size_ = n;
  }
  T& back() { return data_[size_ - 1]; }
  const T& front() const { return data_[0]; }
  T* begin() { return data_; }
  T* end() { return data_ + size_; }
  const T* begin() const { return data_; }
  const T* end() const { return data_ + size_; }
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return cap_; }
  bool empty() const { return size_ == 0; }

  // Resident bytes: all of a malloc'd block; of a mapped one the pages written so far (its
  // elements are written in order), in 2 MiB steps (a huge page is resident once touched).
  std::size_t bytes() const { return bytesAt(size_, cap_); }
  // What bytes() grows by when n more elements are appended.
  std::size_t growthBytes(std::size_t n) const {
    std::size_t cap = cap_;
    while (size_ + n > cap) cap = nextCapacity(cap);
    return bytesAt(size_ + n, cap) - bytes();
  }

 private:
  static std::size_t nextCapacity(std::size_t cap) { return cap == 0 ? 256 : 2 * cap; }
  static std::size_t bytesAt(std::size_t size, std::size_t cap) {
    if (cap * sizeof(T) < page_block::kMapFrom) return cap * sizeof(T);
    const std::size_t step = page_block::kHugePage;
    return (size * sizeof(T) + step - 1) / step * step;
  }
  void grow() {
    const std::size_t cap = nextCapacity(cap_);
    data_ = static_cast<T*>(page_block::resize(data_, cap_ * sizeof(T), cap * sizeof(T)));
    cap_ = cap;
  }
  T* data_ = nullptr;
  std::size_t size_ = 0, cap_ = 0;
};

}  // namespace mrcr
