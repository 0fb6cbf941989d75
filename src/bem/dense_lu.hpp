// Dense complex LU factorisation in place by LAPACK's zgetrf (OpenBLAS: blocked and threaded,
// about 80 % of the machine's complex matrix-multiply rate; bench/bench_bem), solves by zgetrs.
#pragma once
#include <vector>

#include "seaload/core/types.hpp"

namespace seaload::bem_detail {

class DenseLU {
 public:
  // Factorises `matrix` in place (it must outlive this object). NumericalError when singular.
  explicit DenseLU(Eigen::MatrixXcd& matrix);
  Eigen::MatrixXcd solve(const Eigen::MatrixXcd& rhs) const;
  // x with A^T x = rhs (the plain transpose, not the adjoint).
  Eigen::MatrixXcd solve_transposed(const Eigen::MatrixXcd& rhs) const;

 private:
  Eigen::MatrixXcd* lu_;
  std::vector<int> pivots_;
};

// a * b by BLAS's zgemm (the influence matrices times many right-hand sides: several times
// Eigen's own product on this machine).
Eigen::MatrixXcd matrix_product(const Eigen::Ref<const Eigen::MatrixXcd>& a, const Eigen::MatrixXcd& b);
// a^T * b, the same way.
Eigen::MatrixXcd transposed_product(const Eigen::Ref<const Eigen::MatrixXcd>& a, const Eigen::MatrixXcd& b);

}  // namespace seaload::bem_detail
