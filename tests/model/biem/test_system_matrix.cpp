// The engine's matrix storage, its product with a few vectors, and OpenBLAS opened at run time:
// values as Eigen's own matrix would hold them, storage where the huge pages need it, the same
// answers as Eigen's own product and LU.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <malloc.h>
#include <sstream>
#include <string>
#include <vector>
#include <utility>

#include "model/biem/lapack.hpp"
#include "model/biem/row_product.hpp"
#include "model/biem/solver.hpp"
#include "model/biem/system_matrix.hpp"

namespace tl::model {
namespace {

std::uintptr_t address(const SystemMatrix& m) { return reinterpret_cast<std::uintptr_t>(m.data()); }

TEST(SystemMatrix, LargeStorageStartsOnA2MBPageSmallOnACacheLine) {
  // 200² doubles = 320 KB, above the 256 KB from which a huge page pays; 20² is below.
  const SystemMatrix large(200, 200), small(20, 20);
  EXPECT_EQ(address(large) % (std::uintptr_t{2} << 20), 0u);
  EXPECT_EQ(address(small) % 64u, 0u);
}

TEST(SystemMatrix, HoldsCopiesMovesAndAssignmentsAsARowMajorEigenMatrixWould) {
  const Eigen::MatrixXd reference = Eigen::MatrixXd::Random(7, 5);  // column-major
  SystemMatrix m = reference;
  ASSERT_EQ(m.rows(), 7);
  ASSERT_EQ(m.cols(), 5);
  EXPECT_EQ(Eigen::MatrixXd(m), reference);
  EXPECT_EQ(m(2, 3), m.data()[2 * 5 + 3]);  // row-major: LAPACK reads it as the transpose

  SystemMatrix copy = m;
  copy(0, 0) += 1.0;
  EXPECT_EQ(m(0, 0), reference(0, 0)) << "a copy must not share storage";

  const double* storage = m.data();
  SystemMatrix moved = std::move(m);
  EXPECT_EQ(moved.data(), storage);
  EXPECT_EQ(Eigen::MatrixXd(moved), reference);

  // An expression that reads the matrix it is assigned to, into a new size.
  moved = moved.topLeftCorner(3, 2).eval() * 2.0;
  moved = moved.block(1, 0, 2, 2);
  EXPECT_EQ(moved.rows(), 2);
  EXPECT_EQ(Eigen::MatrixXd(moved), (2.0 * reference.block(1, 0, 2, 2)).eval());

  SystemMatrix sum = SystemMatrix::Constant(3, 3, 1.0);
  sum += Eigen::Matrix3d::Identity();
  EXPECT_EQ(sum(1, 1), 2.0);
  EXPECT_EQ(sum(1, 2), 1.0);
  sum.setZero(4, 2);
  EXPECT_EQ(sum.rows(), 4);
  EXPECT_EQ(sum.cwiseAbs().sum(), 0.0);
}

// The line that starts with `field` in the /proc/self/smaps entry of the mapping that holds p
// ("VmFlags:", whose "hg" means advised for huge pages; "AnonHugePages:"), "" if none.
std::string smaps_line(const void* p, const std::string& field) {
  std::ifstream smaps("/proc/self/smaps");
  const auto at = reinterpret_cast<std::uintptr_t>(p);
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    unsigned long begin = 0, end = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> begin >> dash >> end && dash == '-') {
      inside = at >= begin && at < end;
      continue;
    }
    if (inside && line.rfind(field, 0) == 0) return line;
  }
  return "";
}

std::string mapping_flags(const void* p) { return smaps_line(p, "VmFlags:"); }

// The kB of huge pages in the mapping that holds p, −1 if not found.
long huge_kb(const void* p) {
  const std::string line = smaps_line(p, "AnonHugePages:");
  return line.empty() ? -1 : std::stol(line.substr(line.find(':') + 1));
}

TEST(SystemMatrix, TheHeapIsAdvisedForHugePagesOnceAsked) {
  use_huge_page_heap();
  use_huge_page_heap();  // again: nothing more
  // A block from the heap's top after the call lies in advised pages: 4 MB, below glibc's mmap
  // threshold (32 MB once the engine set it) and larger than any block the tests before this
  // one freed, which a smaller one could reuse from below the top.
  std::vector<char> block(std::size_t{4} << 20);
  const std::string flags = mapping_flags(block.data() + block.size() / 2);
  ASSERT_FALSE(flags.empty()) << "no mapping found for the block";
  EXPECT_NE(flags.find(" hg"), std::string::npos) << flags;
}

TEST(SystemMatrix, TheHeapGetsHugePagesWhereverItsTopLies) {
  std::ifstream policy("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string modes;
  std::getline(policy, modes);
  if (modes.empty() || modes.find("[never]") != std::string::npos)
    GTEST_SKIP() << "transparent huge pages are off on this machine";
  // The heap's top put 100-356 KB below a 2 MB boundary: there, glibc's write just past the
  // probe block fell inside the first advised 2 MB page, which then took small pages (the
  // heap's random start did it in half the runs). The threshold as the engine sets it, so
  // that the filler comes from the heap.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  constexpr std::uintptr_t two_mb = std::uintptr_t{2} << 20;
  void* volatile mark = std::malloc(64);
  const auto at = reinterpret_cast<std::uintptr_t>(mark);
  const std::uintptr_t gap = (two_mb - at % two_mb) % two_mb;
  std::vector<char> filler(gap > (356u << 10) ? gap - (256u << 10) : gap + two_mb - (256u << 10));
  use_huge_page_heap();
  // The first block after the call starts the first advised 2 MB page; touched (the vector
  // zeroes it), that page is huge: 2048 kB in the heap, against 0 when it took small pages.
  std::vector<char> block(std::size_t{1} << 20);
  EXPECT_GE(huge_kb(block.data()), 2048)
      << "before the filler, the top was " << gap << " bytes below a 2 MB boundary";
  std::free(mark);
}

TEST(RowProduct, EqualsEigensProductForEveryNumberOfColumns) {
  // The kernel takes four columns at a time and then the rest (3, 2 or 1): each count, and a
  // row length that is not a multiple of the vector width. Sums of 301 products of numbers
  // below 1 in another order: they agree to a few hundred rounding errors, ~1e-13.
  const Eigen::MatrixXd dense = Eigen::MatrixXd::Random(301, 301);
  const SystemMatrix a = dense;
  for (const int m : {1, 2, 3, 4, 5, 7}) {
    const Eigen::MatrixXd v = Eigen::MatrixXd::Random(301, m);
    Eigen::MatrixXd w;
    multiply(a, v, w);
    ASSERT_EQ(w.rows(), 301);
    ASSERT_EQ(w.cols(), m);
    EXPECT_LT((w - dense * v).cwiseAbs().maxCoeff(), 1e-12) << m << " columns";
  }
}

TEST(Lapack, OpenedAtFirstUseGivesEigensSolution) {
  const int n = 300;
  Eigen::MatrixXd a = Eigen::MatrixXd::Random(n, n);
  a.diagonal().array() += n;  // well conditioned, as a BIE matrix is
  const Eigen::MatrixXd b = Eigen::MatrixXd::Random(n, 3);
  const SolveResult lu = DenseLuSolver().solve(a, b);
  const Eigen::MatrixXd x = a.partialPivLu().solve(b);
  // Two LU factorizations of a matrix with condition ~1: they agree to rounding, ~1e-15.
  EXPECT_LT((lu.x - x).norm() / x.norm(), 1e-13);
  EXPECT_GT(lu.rcond, 0.1);
  EXPECT_NE(lapack().dgetrf, nullptr);
}

}  // namespace
}  // namespace tl::model
