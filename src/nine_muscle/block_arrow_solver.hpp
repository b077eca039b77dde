// A SUNDIALS direct linear solver for the nine-muscle Newton matrix M = I - gamma J, which has
// block-arrow structure: each muscle's 8 chain rows depend only on alpha, alpha' and its own 8
// states, while the alpha'' row depends on every state. Block elimination (a Schur complement
// on the two joint states) factors it in O(n) work instead of the dense O(n^3):
//
//   D_i x_i + C_i x_j = b_i          (muscle i's rows; x_j = (alpha, alpha'))
//   R x_c + A_jj x_j   = b_j          (the joint's two rows, R over all chain states)
//   S = A_jj - sum_i R_i D_i^-1 C_i,  x_j = S^-1 (b_j - sum_i R_i D_i^-1 b_i),  x_i = D_i^-1 (b_i - C_i x_j).
//
// It reads M from the dense SUNMatrix that CVODE's linear-solver interface forms, so the
// Jacobian stays a plain dense matrix (its entries outside the arrow are zero by construction,
// nine_muscle/simulator.cpp rhs_jacobian). Each D_i = I - gamma J_ii is non-singular for
// gamma > 0 because the clamped chain's eigenvalues have negative real parts; partial pivoting
// guards the rest. Returns SUNLS_LUFACT_FAIL on a singular or non-finite pivot, which CVODE
// answers with a smaller step.
#pragma once

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

namespace armfit::nine_muscle {

/// A new block-arrow solver for n_muscles chains of 8 states after 2 joint states; free it
/// with SUNLinSolFree. Throws std::bad_alloc on failure.
SUNLinearSolver block_arrow_linear_solver(int n_muscles, SUNContext ctx);

/// The same elimination applied directly: solves M x = b for a column-major dense
/// (2 + 8 n) x (2 + 8 n) matrix M of block-arrow structure. False if M is singular.
/// (For tests; the solver above runs the same code.)
bool block_arrow_solve(int n_muscles, const double* M_colmajor, const double* b, double* x);

}  // namespace armfit::nine_muscle
