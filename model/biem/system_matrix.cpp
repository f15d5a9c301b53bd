// The engine's matrix storage: whole 2 MB pages from 256 KB, advised for huge pages and kept
// for reuse when freed; glibc told to keep the rest of the freed memory.
#include "model/biem/system_matrix.hpp"

#include <cstdint>
#include <cstdlib>
#include <iterator>
#include <map>
#include <mutex>
#include <new>
#include <utility>

#ifdef __linux__
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace tl::model {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;
// Below this a huge page would more than quadruple the memory for a gain of at most 64 faults.
constexpr std::size_t kHugeFrom = std::size_t{256} << 10;
constexpr std::size_t kAlignment = 64;  // a cache line; Eigen::Aligned16 needs 16
constexpr std::size_t kKeptAtMost = std::size_t{1} << 30;

std::size_t round_up(std::size_t bytes, std::size_t to) { return (bytes + to - 1) / to * to; }

void keep_freed_memory() {
#ifdef __GLIBC__
  static std::once_flag once;
  std::call_once(once, [] {
    // For the engine's other buffers (right-hand sides, GMRES's bases): blocks up to 32 MB,
    // glibc's largest mmap threshold on 64 bits, from the heap, the heap not trimmed below
    // 256 MB, so that the next case reuses pages already touched.
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
  });
#endif
}

// A fresh run of `size` bytes (a multiple of 2 MB) starting on a 2 MB boundary: more is mapped
// and the ends cut off, then the run is advised before its first touch.
void* map_huge(std::size_t size) {
#ifdef __linux__
  void* mapped = mmap(nullptr, size + kHugePage, PROT_READ | PROT_WRITE,
                      MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (mapped == MAP_FAILED) throw std::bad_alloc();
  const auto begin = reinterpret_cast<std::uintptr_t>(mapped);
  const std::uintptr_t aligned = round_up(begin, kHugePage);
  if (aligned > begin) munmap(mapped, aligned - begin);
  const std::uintptr_t tail = begin + size + kHugePage - (aligned + size);
  if (tail > 0) munmap(reinterpret_cast<void*>(aligned + size), tail);
  // A failure (no THP in this kernel) leaves ordinary pages: the same numbers, slower.
  madvise(reinterpret_cast<void*>(aligned), size, MADV_HUGEPAGE);
  return reinterpret_cast<void*>(aligned);
#else
  void* p = std::aligned_alloc(kHugePage, size);
  if (p == nullptr) throw std::bad_alloc();
  return p;
#endif
}

void unmap_huge(void* p, std::size_t size) {
#ifdef __linux__
  munmap(p, size);
#else
  (void)size;
  std::free(p);
#endif
}

// The freed huge-page blocks, by size; a process-wide pool shared by every thread.
class KeptBlocks {
 public:
  // The smallest kept block of at least `size` bytes and at most twice that, with its own
  // size; {nullptr, 0} when there is none.
  std::pair<void*, std::size_t> take(std::size_t size) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = blocks_.lower_bound(size);
    if (it == blocks_.end() || it->first > 2 * size) return {nullptr, 0};
    const std::pair<void*, std::size_t> block{it->second, it->first};
    kept_ -= it->first;
    blocks_.erase(it);
    return block;
  }
  // Kept while the pool stays within its bound, else returned to the kernel (the largest
  // blocks first, which are the least likely to fit the next matrix).
  void give(void* p, std::size_t size) {
    const std::lock_guard<std::mutex> lock(mutex_);
    blocks_.emplace(size, p);
    kept_ += size;
    while (kept_ > kKeptAtMost && !blocks_.empty()) {
      const auto largest = std::prev(blocks_.end());
      kept_ -= largest->first;
      unmap_huge(largest->second, largest->first);
      blocks_.erase(largest);
    }
  }

 private:
  std::mutex mutex_;
  std::multimap<std::size_t, void*> blocks_;
  std::size_t kept_ = 0;
};

KeptBlocks& kept_blocks() {
  // Never destroyed: a matrix freed by a static destructor at exit still finds it.
  static KeptBlocks* pool = new KeptBlocks;
  return *pool;
}

}  // namespace

void use_huge_page_heap() {
#if defined(__GLIBC__) && defined(__linux__)
  static std::once_flag once;
  std::call_once(once, [] {
    keep_freed_memory();
    // One arena for every thread: an OpenMP thread's first block would otherwise open an arena
    // of its own, in small pages (a GMRES half solved on the second core took ~100 page faults,
    // 1 ms, there); the engine's threads allocate little, so they hardly contend for it.
    mallopt(M_ARENA_MAX, 1);
    mallopt(M_TOP_PAD, 64 << 20);
    // A block beyond the heap's free top (keepcost) makes glibc extend it by the pad now and
    // is carved from where the free top begins; freed, it leaves the new top, untouched, to be
    // advised (volatile: else the pair is optimized away).
    const std::size_t probe_bytes = mallinfo2().keepcost + (std::size_t{1} << 20);
    void* volatile probe = std::malloc(probe_bytes);
    if (probe == nullptr) return;
    const auto top = reinterpret_cast<std::uintptr_t>(probe);
    std::free(probe);
    const auto end = reinterpret_cast<std::uintptr_t>(sbrk(0));
    // Carving the block, glibc wrote the header of the top left after it just past its end,
    // before any advice: that touch gave its 2 MB page small pages for good. So the advice
    // starts at the next whole 2 MB page (from the block's start, it fell inside the first
    // advised page half the time, by where the heap's random start put the top: 760 page
    // faults for a 900-panel predict instead of 290).
    constexpr std::uintptr_t top_header = 32;  // the header and the block's rounding, at most
    const std::uintptr_t begin = round_up(top + probe_bytes + top_header, kHugePage);
    if (end <= begin) return;
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
    // The top below the first whole 2 MB page is not advised: a block over it, never freed and
    // never touched (so no memory, only addresses), makes the next ones start in advised pages.
    constexpr std::uintptr_t header = 16;  // the next block's own header, before its data
    if (begin > top + header) {
      static void* volatile below_the_advised_pages = std::malloc(begin - top - header);
      (void)below_the_advised_pages;
    }
  });
#endif
}

MatrixStorage::MatrixStorage(std::size_t bytes) {
  keep_freed_memory();
  if (bytes < kHugeFrom) {
    bytes_ = round_up(bytes == 0 ? 1 : bytes, kAlignment);
    data_ = static_cast<double*>(std::aligned_alloc(kAlignment, bytes_));
    if (data_ == nullptr) throw std::bad_alloc();
    return;
  }
  const std::size_t size = round_up(bytes, kHugePage);
  auto [p, kept_size] = kept_blocks().take(size);
  if (p == nullptr) {
    p = map_huge(size);
    kept_size = size;
  }
  data_ = static_cast<double*>(p);
  bytes_ = kept_size;  // a kept block may be larger than asked: it goes back whole
}

MatrixStorage::~MatrixStorage() {
  if (data_ == nullptr) return;
  if (bytes_ < kHugeFrom)
    std::free(data_);
  else
    kept_blocks().give(data_, bytes_);
}

void SystemMatrix::resize(Eigen::Index rows, Eigen::Index cols) {
  const auto bytes =
      static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols) * sizeof(double);
  if (bytes > storage_.bytes()) storage_ = MatrixStorage(bytes);
  point_at(storage_.data(), rows, cols);
}

void SystemMatrix::swap(SystemMatrix& other) noexcept {
  const Eigen::Index rows = this->rows(), cols = this->cols();
  point_at(other.data(), other.rows(), other.cols());
  other.point_at(storage_.data(), rows, cols);
  storage_.swap(other.storage_);
}

// Eigen's documented way to move a Map onto other storage: construct it anew in place.
void SystemMatrix::point_at(double* data, Eigen::Index rows, Eigen::Index cols) {
  new (static_cast<Base*>(this)) Base(data, rows, cols);
}

}  // namespace tl::model
