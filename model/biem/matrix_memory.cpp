// madvise(MADV_HUGEPAGE) on the whole pages of a large buffer; glibc told to keep freed memory.
#include "model/biem/matrix_memory.hpp"

#include <cstdint>
#include <mutex>

#ifdef __linux__
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace tl::model {

void advise_huge_pages(const void* data, std::size_t bytes) {
#ifdef __linux__
  static std::once_flag keep_freed;
  std::call_once(keep_freed, [] {
#ifdef __GLIBC__
    // 32 MB is glibc's largest mmap threshold on 64 bits; larger blocks are mapped (and then in
    // huge pages, below) whatever is set here.
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
  });
  // Below two huge pages nothing is gained and up to 2 MB per buffer could be wasted.
  if (data == nullptr || bytes < (std::size_t{4} << 20)) return;
  const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + page - 1) / page * page;
  const std::uintptr_t last = (begin + bytes) / page * page;
  // A failure (no THP in this kernel, EINVAL) leaves ordinary pages: the same numbers, slower.
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

}  // namespace tl::model
