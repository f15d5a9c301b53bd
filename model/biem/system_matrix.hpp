// The engine's large matrix: row-major, in storage of its own that the kernel backs with 2 MB
// pages, because on the development machine (a virtual machine) the first touch of a 4 KB page
// costs more than the kernels that fill it.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <utility>

namespace tl::model {

using RowMajorMatrixXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Storage for a matrix of at least `bytes`, aligned to a cache line. From 256 KB it is whole
// 2 MB pages, 2 MB-aligned and advised (madvise MADV_HUGEPAGE) before anything touches it, so
// that each 2 MB is one page fault instead of 512; measured in fresh processes, 1.8 MB (a
// 900-panel CSDL's even half) first touched in 6.5–7.0 ms in 4 KB pages and 0.26–0.33 ms in a
// huge page, and `bench_biem`'s "first touch", 96 MB on 2 threads, 0.20 s against
// 0.003–0.007 s at rest. Such blocks are kept when freed (up to 1 GiB in all) and handed out again
// for a matrix of up to their size and no less than half of it: a sweep's next case, an
// estimate's coarser mesh, a session's next point find their pages touched already (glibc's
// aligned blocks were not reused: two 600² matrices a case grew the heap by 4 MB a case, to
// 72 MB). Throws std::bad_alloc. A hint only: where the kernel has no transparent huge pages,
// nothing but the rounding changes.
class MatrixStorage {
 public:
  MatrixStorage() = default;
  explicit MatrixStorage(std::size_t bytes);
  ~MatrixStorage();
  MatrixStorage(MatrixStorage&& other) noexcept { swap(other); }
  MatrixStorage& operator=(MatrixStorage&& other) noexcept {
    swap(other);
    return *this;
  }
  MatrixStorage(const MatrixStorage&) = delete;
  MatrixStorage& operator=(const MatrixStorage&) = delete;

  double* data() const { return data_; }
  std::size_t bytes() const { return bytes_; }  // what was allocated: at least what was asked
  void swap(MatrixStorage& other) noexcept {
    std::swap(data_, other.data_);
    std::swap(bytes_, other.bytes_);
  }

 private:
  double* data_ = nullptr;
  std::size_t bytes_ = 0;
};

// From here on the process's heap grows in steps of 64 MB, each advised for huge pages before
// anything touches it, and is not given back below 256 MB: the many small blocks of a mesh, its
// images, the far-field arrays and the solver's bases then fault in 2 MB at a time: a 900-panel
// `tunnellab predict` took 922 page faults after its matrices had their own huge pages, and 282
// with this (a fault costs 15–25 µs on the development machine, a virtual one). For the
// commands that run the engine, once (later calls do nothing); a hint only: where the kernel has
// no transparent huge pages, nothing changes.
void use_huge_page_heap();

// The BIE matrix as it is assembled: row by row, each thread writing whole rows of its own (rows
// of a column-major matrix written by two threads share cache lines, and a transposing copy of
// an (N/2)² block cost more than the far-field kernels that fill it). LAPACK reads it as the
// column-major Aᵀ and is asked for the transposed operation, so it is never copied.
// An Eigen::Map over a MatrixStorage (Eigen's own matrices take theirs from malloc, which gives
// neither the alignment nor the advice in time): it reads and writes like a RowMajorMatrixXd,
// owns its storage, and its values are unset after resize().
class SystemMatrix : public Eigen::Map<RowMajorMatrixXd, Eigen::Aligned16> {
 public:
  using Base = Eigen::Map<RowMajorMatrixXd, Eigen::Aligned16>;

  SystemMatrix() : Base(nullptr, 0, 0) {}
  SystemMatrix(Eigen::Index rows, Eigen::Index cols) : SystemMatrix() { resize(rows, cols); }
  SystemMatrix(const SystemMatrix& other) : SystemMatrix() { *this = other; }
  SystemMatrix(SystemMatrix&& other) noexcept : SystemMatrix() { swap(other); }
  // From any matrix expression (an Eigen::MatrixXd in the tests): a copy.
  template <typename Derived>
  SystemMatrix(const Eigen::DenseBase<Derived>& other) : SystemMatrix() {  // NOLINT: implicit
    *this = other;
  }

  SystemMatrix& operator=(const SystemMatrix& other) {
    if (this != &other) assign(other);
    return *this;
  }
  SystemMatrix& operator=(SystemMatrix&& other) noexcept {
    swap(other);
    return *this;
  }
  template <typename Derived>
  SystemMatrix& operator=(const Eigen::DenseBase<Derived>& other) {
    assign(other);
    return *this;
  }
  using Base::operator+=;
  using Base::operator-=;

  // rows × cols in the storage it has when that is large enough, else in new storage; the old
  // values are not kept.
  void resize(Eigen::Index rows, Eigen::Index cols);
  void setZero(Eigen::Index rows, Eigen::Index cols) {
    resize(rows, cols);
    Base::setZero();
  }
  using Base::setZero;

  void swap(SystemMatrix& other) noexcept;

 private:
  // Into new storage when the size changes, filled before the old is freed (other may read it).
  template <typename Derived>
  void assign(const Eigen::DenseBase<Derived>& other) {
    if (other.rows() == rows() && other.cols() == cols()) {
      Base::operator=(other);
      return;
    }
    SystemMatrix fresh(other.rows(), other.cols());
    fresh.Base::operator=(other);
    swap(fresh);
  }
  void point_at(double* data, Eigen::Index rows, Eigen::Index cols);

  MatrixStorage storage_;
};

}  // namespace tl::model
