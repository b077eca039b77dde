// SUNDIALS objects of fixed size for CVODE: N_Vectors of length 2 (the arm's state theta,
// theta') and 4 (with the two muscles' activations, integrated under a continuous
// stimulation law), direct linear solvers for the 2x2 and 4x4 Newton systems, and a
// fixed-point nonlinear solver for either.
//
// The Debian 12 SUNDIALS 6.4 libraries are built without optimisation (-O0), and their
// serial N_Vector loops over a run-time length; on a two-state system those vector
// operations were the largest part of a step. Here every operation is a fixed two-element
// loop compiled with the engine, and the fused and vector-array operations CVODE uses
// (N_VLinearCombination, N_VScaleAddMulti, N_VScaleVectorArray, ...) are provided, so each
// costs one indirect call. SUNDIALS' dense linear solver accepts only its own vector kinds,
// hence the small solver of its own. The fixed-point nonlinear solver does CVODE's
// functional iteration without going through the unoptimised module and CVODE's
// unoptimised system function.
//
// Internal to the engine (src/simulate).
#pragma once

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nonlinearsolver.h>
#include <sundials/sundials_nvector.h>

namespace armfit::detail {

/// A new length-2 vector, zero-initialised, or nullptr when out of memory. Release it with
/// N_VDestroy. Its clones (made by CVODE and the nonlinear solvers) are of the same kind.
N_Vector new_fixed2_vector(SUNContext ctx);

/// A new length-4 vector, zero-initialised, or nullptr when out of memory; as
/// new_fixed2_vector otherwise (the same operations, looped over four elements).
N_Vector new_fixed4_vector(SUNContext ctx);

/// True when v was made by new_fixed2_vector (or is a clone of one).
bool is_fixed2_vector(N_Vector v);
/// True when v was made by new_fixed4_vector (or is a clone of one).
bool is_fixed4_vector(N_Vector v);

/// The two elements of a vector made by new_fixed2_vector (also N_VGetArrayPointer(v)).
double* fixed2_data(N_Vector v);
/// The elements of a vector of either length (N_VGetArrayPointer(v)).
double* fixed_data(N_Vector v);

/// A direct linear solver (SUNLINEARSOLVER_DIRECT) for a 2x2 SUNDenseMatrix and vectors of
/// new_fixed2_vector: setup factors the matrix (SUNLS_LUFACT_FAIL, recoverable, when it is
/// singular), solve applies the factors. nullptr when out of memory. Release with
/// SUNLinSolFree.
SUNLinearSolver new_dense2_solver(SUNContext ctx);

/// As new_dense2_solver for a 4x4 SUNDenseMatrix and vectors of new_fixed4_vector: LU
/// factors with partial pivoting (SUNLS_LUFACT_FAIL, recoverable, on an exactly zero pivot).
SUNLinearSolver new_dense4_solver(SUNContext ctx);

/// Right-hand side f(t, y) of a system of the template vector's length (2 or 4) for
/// new_cvode_fixed_point_solver: returns 0 on success, > 0 for a recoverable failure (CVODE
/// retries with a smaller step), < 0 to stop the integration (CVode then returns
/// CV_RHSFUNC_FAIL). Called by the solver.
using FixedRhs = int (*)(double t, const double* y, double* f, void* data);
using Fixed2Rhs = FixedRhs;

/// A fixed-point (functional iteration) SUNNonlinearSolver for CVODE with vectors of
/// new_fixed2_vector or new_fixed4_vector (the length of `tmpl`), without acceleration: the same iteration as SUNNonlinSol_FixedPoint
/// with m = 0 on CVODE's system, y_cor <- gamma f(t_n, y_pred + y_cor) - rl1 zn[1], the
/// data taken from CVodeGetNonlinearSystemData, and CVODE's own convergence test. `rhs` is
/// called directly, so CVODE's counter of right-hand-side evaluations does not include
/// these (count them in rhs). nullptr when out of memory. Release with SUNNonlinSolFree
/// after CVodeFree.
SUNNonlinearSolver new_cvode_fixed_point_solver(SUNContext ctx, N_Vector tmpl, FixedRhs rhs, void* data);

}  // namespace armfit::detail
