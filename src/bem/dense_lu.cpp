#include "bem/dense_lu.hpp"

#include <string>

#include "seaload/core/errors.hpp"

extern "C" {
// LAPACK (Fortran calling convention).
void zgetrf_(const int* m, const int* n, std::complex<double>* a, const int* lda, int* ipiv, int* info);
void zgetrs_(const char* trans, const int* n, const int* nrhs, const std::complex<double>* a, const int* lda, const int* ipiv,
             std::complex<double>* b, const int* ldb, int* info);
void zgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k, const std::complex<double>* alpha,
            const std::complex<double>* a, const int* lda, const std::complex<double>* b, const int* ldb,
            const std::complex<double>* beta, std::complex<double>* c, const int* ldc);
}

namespace seaload::bem_detail {

DenseLU::DenseLU(Eigen::MatrixXcd& matrix) : lu_(&matrix), pivots_(matrix.rows()) {
  const int n = static_cast<int>(matrix.rows());
  int info = 0;
  if (n > 0) zgetrf_(&n, &n, matrix.data(), &n, pivots_.data(), &info);
  if (info != 0) throw NumericalError("the influence matrix is singular (LAPACK zgetrf info " + std::to_string(info) + ")");
}

namespace {

Eigen::MatrixXcd lu_solve(const char* trans, const Eigen::MatrixXcd& lu, const std::vector<int>& pivots, const Eigen::MatrixXcd& rhs) {
  Eigen::MatrixXcd x = rhs;
  const int n = static_cast<int>(lu.rows()), m = static_cast<int>(rhs.cols());
  int info = 0;
  if (n > 0 && m > 0) zgetrs_(trans, &n, &m, lu.data(), &n, pivots.data(), x.data(), &n, &info);
  if (info != 0) throw NumericalError("LAPACK zgetrs info " + std::to_string(info));
  return x;
}

// op(a) * b with op(a) = a ("N") or a^T ("T").
Eigen::MatrixXcd product(const char* trans, const Eigen::Ref<const Eigen::MatrixXcd>& a, const Eigen::MatrixXcd& b) {
  const bool transposed = trans[0] == 'T';
  const long rows = transposed ? a.cols() : a.rows(), inner = transposed ? a.rows() : a.cols();
  if (inner != b.rows()) throw NumericalError("matrix_product: the inner dimensions differ");
  Eigen::MatrixXcd c(rows, b.cols());
  const int m = static_cast<int>(rows), n = static_cast<int>(b.cols()), k = static_cast<int>(inner);
  const int lda = static_cast<int>(a.outerStride()), ldb = static_cast<int>(b.rows());
  const std::complex<double> one(1), zero(0);
  if (m > 0 && n > 0 && k > 0)
    zgemm_(trans, "N", &m, &n, &k, &one, a.data(), &lda, b.data(), &ldb, &zero, c.data(), &m);
  else
    c.setZero();
  return c;
}

}  // namespace

Eigen::MatrixXcd DenseLU::solve(const Eigen::MatrixXcd& rhs) const { return lu_solve("N", *lu_, pivots_, rhs); }
Eigen::MatrixXcd DenseLU::solve_transposed(const Eigen::MatrixXcd& rhs) const { return lu_solve("T", *lu_, pivots_, rhs); }

Eigen::MatrixXcd matrix_product(const Eigen::Ref<const Eigen::MatrixXcd>& a, const Eigen::MatrixXcd& b) { return product("N", a, b); }
Eigen::MatrixXcd transposed_product(const Eigen::Ref<const Eigen::MatrixXcd>& a, const Eigen::MatrixXcd& b) { return product("T", a, b); }

}  // namespace seaload::bem_detail
