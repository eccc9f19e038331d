#include "validation/dense_eigenvalues.hpp"

#include <stdexcept>
#include <string>
#include <vector>

extern "C" void dgeev_(const char* jobvl, const char* jobvr, const int* n, double* a, const int* lda, double* wr,
                       double* wi, double* vl, const int* ldvl, double* vr, const int* ldvr, double* work,
                       const int* lwork, int* info);

namespace bendcap {

Eigen::VectorXcd dense_eigenvalues(const Eigen::MatrixXd& A) {
  if (A.rows() != A.cols()) throw std::invalid_argument("dense_eigenvalues: the matrix is not square");
  const int n = int(A.rows()), one = 1;
  Eigen::MatrixXd a = A;  // dgeev overwrites its input
  std::vector<double> wr(n), wi(n);
  double unused = 0.0, work_size = 0.0;
  int info = 0, query = -1;
  dgeev_("N", "N", &n, a.data(), &n, wr.data(), wi.data(), &unused, &one, &unused, &one, &work_size, &query, &info);
  int lwork = int(work_size);
  std::vector<double> work(lwork);
  dgeev_("N", "N", &n, a.data(), &n, wr.data(), wi.data(), &unused, &one, &unused, &one, work.data(), &lwork, &info);
  if (info != 0) throw std::runtime_error("dense_eigenvalues: LAPACK dgeev failed, info = " + std::to_string(info));
  Eigen::VectorXcd eig(n);
  for (int i = 0; i < n; ++i) eig[i] = {wr[i], wi[i]};
  return eig;
}

}  // namespace bendcap
