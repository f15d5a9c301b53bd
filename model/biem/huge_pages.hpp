// Large matrices placed in transparent huge pages, where the first touch of 4 KB pages costs
// more than the kernels that fill them.
#pragma once

#include <Eigen/Core>
#include <cstddef>

namespace tl::model {

// Asks the kernel (madvise MADV_HUGEPAGE) to back [data, data + bytes) with 2 MB pages when it
// is first touched. Measured on the development machine (a virtual machine, 2 cores): touching
// 96 MB of new memory took 0.60–0.65 s in 4 KB pages and 0.03 s in huge pages (load 6), which
// was most of the assembly of a 4900-panel sphere. A hint only: where the kernel has no
// transparent huge pages (or `never`), or for less than 4 MB, nothing changes.
void advise_huge_pages(const void* data, std::size_t bytes);

// m.resize(rows, cols), the new storage advised as above before anything touches it.
template <typename Matrix>
void resize_in_huge_pages(Matrix& m, Eigen::Index rows, Eigen::Index cols) {
  m.resize(rows, cols);
  advise_huge_pages(m.data(), static_cast<std::size_t>(m.size()) * sizeof(typename Matrix::Scalar));
}

}  // namespace tl::model
