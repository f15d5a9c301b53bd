// The product of the BIE matrix with a few vectors, the one operation of GMRES.
#pragma once

#include <Eigen/Core>

#include "model/biem/system_matrix.hpp"

namespace tl::model {

// w = a v for a row-major a and a narrow v (the seven right-hand sides of a prediction): each
// row of a read once, from memory, and dotted with every column of v, on the cores; the loop is
// cloned for AVX2/FMA and AVX-512 and chosen at run time. For so narrow a v the product is bound
// by reading a, as OpenBLAS's dgemm is, which it replaces here: a small prediction need not load
// OpenBLAS (6-7 ms) nor pay its first call (6-8 ms of page faults) for it.
void multiply(const SystemMatrix& a, const Eigen::MatrixXd& v, Eigen::MatrixXd& w);

// The work of one such product in threads_for's units (~100 ns): a multiply-add is about a
// three-hundredth of one.
double product_work(const SystemMatrix& a, const Eigen::MatrixXd& v);

}  // namespace tl::model
