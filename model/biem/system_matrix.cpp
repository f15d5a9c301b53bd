// The engine's matrix storage: 2 MB-aligned and advised for huge pages from 256 KB; glibc told
// to keep freed memory.
#include "model/biem/system_matrix.hpp"

#include <cstdlib>
#include <mutex>
#include <new>
#include <utility>

#ifdef __linux__
#include <malloc.h>
#include <sys/mman.h>
#endif

namespace tl::model {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;
// Below this a huge page would more than quadruple the memory for a gain of at most 64 faults.
constexpr std::size_t kHugeFrom = std::size_t{256} << 10;
constexpr std::size_t kAlignment = 64;  // a cache line; Eigen::Aligned16 needs 16

void keep_freed_memory() {
#ifdef __GLIBC__
  static std::once_flag once;
  std::call_once(once, [] {
    // 32 MB is glibc's largest mmap threshold on 64 bits; larger blocks are mapped (and then
    // in huge pages, below) whatever is set here.
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
  });
#endif
}

std::size_t round_up(std::size_t bytes, std::size_t to) { return (bytes + to - 1) / to * to; }

}  // namespace

double* allocate_matrix_storage(std::size_t bytes) {
  keep_freed_memory();
  const bool huge = bytes >= kHugeFrom;
  const std::size_t alignment = huge ? kHugePage : kAlignment;
  const std::size_t size = round_up(bytes == 0 ? 1 : bytes, alignment);
  void* p = std::aligned_alloc(alignment, size);
  if (p == nullptr) throw std::bad_alloc();
#ifdef __linux__
  // glibc writes its bookkeeping before the block and after its end, so these pages are
  // untouched: each 2 MB of them becomes one huge page at its first touch. A failure (no THP
  // in this kernel) leaves ordinary pages: the same numbers, slower.
  if (huge) madvise(p, size, MADV_HUGEPAGE);
#endif
  return static_cast<double*>(p);
}

void SystemMatrix::Free::operator()(double* p) const noexcept { std::free(p); }

void SystemMatrix::resize(Eigen::Index rows, Eigen::Index cols) {
  if (rows == this->rows() && cols == this->cols() && (storage_ || rows * cols == 0)) return;
  const auto count = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
  std::unique_ptr<double, Free> storage(allocate_matrix_storage(count * sizeof(double)));
  point_at(storage.get(), rows, cols);
  storage_ = std::move(storage);
}

void SystemMatrix::swap(SystemMatrix& other) noexcept {
  const Eigen::Index rows = this->rows(), cols = this->cols();
  point_at(other.data(), other.rows(), other.cols());
  other.point_at(storage_.get() ? storage_.get() : nullptr, rows, cols);
  storage_.swap(other.storage_);
}

// Eigen's documented way to move a Map onto other storage: construct it anew in place.
void SystemMatrix::point_at(double* data, Eigen::Index rows, Eigen::Index cols) {
  new (static_cast<Base*>(this)) Base(data, rows, cols);
}

}  // namespace tl::model
