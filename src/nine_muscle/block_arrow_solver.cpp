#include "nine_muscle/block_arrow_solver.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <new>
#include <vector>

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "armfit/nine_muscle/chain.hpp"

namespace armfit::nine_muscle {
namespace {

using Block = Eigen::Matrix<double, chain_states, chain_states>;
using Coupling = Eigen::Matrix<double, chain_states, 2>;

// The factors of one matrix: each chain block's LU, D_i^-1 C_i, R_i, and the Schur complement.
struct Factors {
  int n_muscles = 0;
  std::vector<Eigen::PartialPivLU<Block>> lu;
  std::vector<Coupling> DinvC;
  std::vector<Eigen::Matrix<double, 2, chain_states>> R;
  Eigen::Matrix2d S;
  Eigen::Matrix2d S_inv;
  std::vector<Eigen::Matrix<double, chain_states, 1>> y;  // solve's work space (no allocation there)

  explicit Factors(int n) : n_muscles(n), lu(static_cast<std::size_t>(n)), DinvC(static_cast<std::size_t>(n)),
                            R(static_cast<std::size_t>(n)), y(static_cast<std::size_t>(n)) {}

  // M(r, c) of a column-major matrix with leading dimension ld.
  bool factor(const double* M, long ld) {
    auto at = [&](long r, long c) { return M[c * ld + r]; };
    S << at(0, 0), at(0, 1), at(1, 0), at(1, 1);
    for (int i = 0; i < n_muscles; ++i) {
      const long o = 2 + static_cast<long>(chain_states) * i;
      Block D;
      Coupling C;
      for (int r = 0; r < chain_states; ++r) {
        for (int c = 0; c < chain_states; ++c) D(r, c) = at(o + r, o + c);
        C(r, 0) = at(o + r, 0);
        C(r, 1) = at(o + r, 1);
        R[static_cast<std::size_t>(i)](0, r) = at(0, o + r);
        R[static_cast<std::size_t>(i)](1, r) = at(1, o + r);
      }
      auto& f = lu[static_cast<std::size_t>(i)];
      f.compute(D);
      // PartialPivLU does not report singularity: check the pivots (U's diagonal).
      const auto& U = f.matrixLU();
      for (int k = 0; k < chain_states; ++k)
        if (!(std::abs(U(k, k)) > 0) || !std::isfinite(U(k, k))) return false;
      DinvC[static_cast<std::size_t>(i)] = f.solve(C);
      S -= R[static_cast<std::size_t>(i)] * DinvC[static_cast<std::size_t>(i)];
    }
    const double det = S.determinant();
    if (!(std::abs(det) > 0) || !std::isfinite(det)) return false;
    S_inv = S.inverse();
    return true;
  }

  void solve(const double* b, double* x) {
    Eigen::Vector2d bj(b[0], b[1]);
    for (int i = 0; i < n_muscles; ++i) {
      const auto bi = Eigen::Map<const Eigen::Matrix<double, chain_states, 1>>(b + 2 + chain_states * i);
      y[static_cast<std::size_t>(i)] = lu[static_cast<std::size_t>(i)].solve(bi);
      bj -= R[static_cast<std::size_t>(i)] * y[static_cast<std::size_t>(i)];
    }
    const Eigen::Vector2d xj = S_inv * bj;
    x[0] = xj(0);
    x[1] = xj(1);
    for (int i = 0; i < n_muscles; ++i) {
      Eigen::Map<Eigen::Matrix<double, chain_states, 1>> xi(x + 2 + chain_states * i);
      xi = y[static_cast<std::size_t>(i)] - DinvC[static_cast<std::size_t>(i)] * xj;
    }
  }
};

Factors* content(SUNLinearSolver S) { return static_cast<Factors*>(S->content); }

SUNLinearSolver_Type get_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID get_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int initialize(SUNLinearSolver) { return SUNLS_SUCCESS; }

int setup(SUNLinearSolver S, SUNMatrix A) noexcept {
  Factors* f = content(S);
  if (SUNMatGetID(A) != SUNMATRIX_DENSE || SUNDenseMatrix_Rows(A) != 2 + chain_states * f->n_muscles)
    return SUNLS_ILL_INPUT;
  return f->factor(SUNDenseMatrix_Data(A), SUNDenseMatrix_Rows(A))
             ? SUNLS_SUCCESS
             : SUNLS_LUFACT_FAIL;
}

int solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, realtype) noexcept {
  content(S)->solve(N_VGetArrayPointer(b), N_VGetArrayPointer(x));  // x may alias b: b is read first
  return SUNLS_SUCCESS;
}

int free_solver(SUNLinearSolver S) {
  if (!S) return SUNLS_SUCCESS;
  delete content(S);
  S->content = nullptr;
  SUNLinSolFreeEmpty(S);
  return SUNLS_SUCCESS;
}

}  // namespace

SUNLinearSolver block_arrow_linear_solver(int n_muscles, SUNContext ctx) {
  SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
  if (!S) throw std::bad_alloc();
  S->ops->gettype = get_type;
  S->ops->getid = get_id;
  S->ops->initialize = initialize;
  S->ops->setup = setup;
  S->ops->solve = solve;
  S->ops->free = free_solver;
  try {
    S->content = new Factors(n_muscles);
  } catch (...) {
    SUNLinSolFreeEmpty(S);
    throw;
  }
  return S;
}

bool block_arrow_solve(int n_muscles, const double* M, const double* b, double* x) {
  Factors f(n_muscles);
  const long n = 2 + static_cast<long>(chain_states) * n_muscles;
  if (!f.factor(M, n)) return false;
  f.solve(b, x);
  return true;
}

}  // namespace armfit::nine_muscle
