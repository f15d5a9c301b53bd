// madvise(MADV_HUGEPAGE) on the whole pages of a large buffer.
#include "model/biem/huge_pages.hpp"

#include <cstdint>

#ifdef __linux__
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace tl::model {

void advise_huge_pages(const void* data, std::size_t bytes) {
#ifdef __linux__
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
