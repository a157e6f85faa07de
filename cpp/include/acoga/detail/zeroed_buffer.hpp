// A zero-filled array that costs what is touched of it: see ZeroedBuffer.
#pragma once

#include <cstdlib>
#include <cstring>
#include <new>
#include <utility>

#if defined(__unix__) || defined(__APPLE__)
#include <sys/mman.h>
#define ACOGA_HAVE_MMAP 1
#endif

namespace acoga::detail {

// An array of `n` zeros. A large one is mapped straight from the system, which hands out zeroed
// pages as they are first touched, so the parts a run never reaches cost nothing. (calloc does
// not do that reliably: once a process has freed a large block, glibc raises its threshold for
// mapping and serves the next from the heap, zeroing it all by hand.) Copies copy the contents.
template <class T>
class ZeroedBuffer {
 public:
  explicit ZeroedBuffer(std::size_t n = 0) : n_(n) { p_ = allocate(n, mapped_); }
  ZeroedBuffer(const ZeroedBuffer& o) : n_(o.n_) {
    p_ = allocate(n_, mapped_);
    if (n_) std::memcpy(p_, o.p_, n_ * sizeof(T));
  }
  ZeroedBuffer(ZeroedBuffer&& o) noexcept { swap(o); }
  ZeroedBuffer& operator=(ZeroedBuffer o) noexcept {
    swap(o);
    return *this;
  }
  ~ZeroedBuffer() { release(); }

  std::size_t size() const noexcept { return n_; }
  T* data() noexcept { return p_; }
  const T* data() const noexcept { return p_; }
  T& operator[](std::size_t i) noexcept { return p_[i]; }
  const T& operator[](std::size_t i) const noexcept { return p_[i]; }
  void fill_zero() noexcept {
    if (n_) std::memset(p_, 0, n_ * sizeof(T));
  }

 private:
  // From this size (16 pages) a buffer is mapped rather than taken from calloc.
  static constexpr std::size_t map_from_bytes = 64 * 1024;

  void swap(ZeroedBuffer& o) noexcept {
    std::swap(n_, o.n_);
    std::swap(p_, o.p_);
    std::swap(mapped_, o.mapped_);
  }
  static T* allocate(std::size_t n, bool& mapped) {
    mapped = false;
    if (n == 0) return nullptr;
#ifdef ACOGA_HAVE_MMAP
    if (n * sizeof(T) >= map_from_bytes) {
      void* p = ::mmap(nullptr, n * sizeof(T), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      if (p == MAP_FAILED) throw std::bad_alloc();
      mapped = true;
      return static_cast<T*>(p);
    }
#endif
    T* p = static_cast<T*>(std::calloc(n, sizeof(T)));
    if (!p) throw std::bad_alloc();
    return p;
  }
  void release() noexcept {
    if (!p_) return;
#ifdef ACOGA_HAVE_MMAP
    if (mapped_) {
      ::munmap(p_, n_ * sizeof(T));
      return;
    }
#endif
    std::free(p_);
  }

  std::size_t n_ = 0;
  T* p_ = nullptr;
  bool mapped_ = false;
};

}  // namespace acoga::detail
