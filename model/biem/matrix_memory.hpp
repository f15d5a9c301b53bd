// Where the engine's large matrices get their memory: in transparent huge pages, and from memory
// the process keeps, because on the development machine (a virtual machine) the first touch of
// a 4 KB page costs more than the kernels that fill it.
#pragma once

#include <Eigen/Core>
#include <cstddef>

namespace tl::model {

// Asks the kernel (madvise MADV_HUGEPAGE) to back [data, data + bytes) with 2 MB pages when it
// is first touched. Measured (bench_biem, "first touch"): two 2450² matrices, 96 MB, took
// 0.59–0.60 s to touch in 4 KB pages and 0.05 s in huge pages (load 7), which was most of the
// assembly of a 4900-panel sphere. A hint only: where the kernel has no transparent huge pages
// (or `never`), or for less than 4 MB, nothing changes.
// The first call also keeps freed memory in the process (glibc: blocks up to 32 MB from the
// heap, the heap not trimmed below 256 MB), so that the next case of a sweep reuses pages
// already touched instead of faulting in new ones: a process-wide setting, harmless to the
// rest of the program (its memory is returned when it exits).
void advise_huge_pages(const void* data, std::size_t bytes);

// m.resize(rows, cols), the new storage advised as above before anything touches it.
template <typename Matrix>
void resize_in_huge_pages(Matrix& m, Eigen::Index rows, Eigen::Index cols) {
  m.resize(rows, cols);
  advise_huge_pages(m.data(), static_cast<std::size_t>(m.size()) * sizeof(typename Matrix::Scalar));
}

}  // namespace tl::model
