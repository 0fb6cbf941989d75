#include "bem/dense_lu.hpp"

#include <string>

#include "seaload/core/errors.hpp"

extern "C" {
// LAPACK (Fortran calling convention).
void zgetrf_(const int* m, const int* n, std::complex<double>* a, const int* lda, int* ipiv, int* info);
void zgetrs_(const char* trans, const int* n, const int* nrhs, const std::complex<double>* a, const int* lda, const int* ipiv,
             std::complex<double>* b, const int* ldb, int* info);
}

namespace seaload::bem_detail {

DenseLU::DenseLU(Eigen::MatrixXcd& matrix) : lu_(&matrix), pivots_(matrix.rows()) {
  const int n = static_cast<int>(matrix.rows());
  int info = 0;
  if (n > 0) zgetrf_(&n, &n, matrix.data(), &n, pivots_.data(), &info);
  if (info != 0) throw NumericalError("the influence matrix is singular (LAPACK zgetrf info " + std::to_string(info) + ")");
}

Eigen::MatrixXcd DenseLU::solve(const Eigen::MatrixXcd& rhs) const {
  Eigen::MatrixXcd x = rhs;
  const int n = static_cast<int>(lu_->rows()), m = static_cast<int>(rhs.cols());
  int info = 0;
  if (n > 0 && m > 0) zgetrs_("N", &n, &m, lu_->data(), &n, pivots_.data(), x.data(), &n, &info);
  if (info != 0) throw NumericalError("LAPACK zgetrs info " + std::to_string(info));
  return x;
}

}  // namespace seaload::bem_detail
