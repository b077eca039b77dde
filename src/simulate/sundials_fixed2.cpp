#include "simulate/sundials_fixed2.hpp"

#include <cvode/cvode.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <new>

namespace armfit::detail {

namespace {

// Every operation is a loop over the compile-time length N (2: theta, theta'; 4: with the
// two activations). Each component is computed with the same operations in the same order
// as the hand-written two-element code this replaced, so the length-2 results are
// unchanged bit for bit (sums start from 0.0, and 0.0 + x is x exactly).
// Each vector's data, and each solver's state below, has a cache line of its own: the fit runs
// one simulator per thread, and CVODE's vectors of two simulators were allocated side by side
// (16-byte blocks, two to a line), so the threads' writes at every step evicted each other's
// lines (false sharing: the objective on 2 threads took 425 instead of 347 us).
template <int N>
struct alignas(64) Content {
  alignas(16) double v[N] = {};
};

template <int N>
inline double* D(N_Vector x) { return static_cast<Content<N>*>(x->content)->v; }

template <int N>
struct Ops {
  // ---- constructors, destructor, utilities ----------------------------------------------
  static N_Vector_ID get_id(N_Vector) noexcept { return SUNDIALS_NVEC_CUSTOM; }

  static void destroy(N_Vector x) noexcept {
    if (!x) return;
    delete static_cast<Content<N>*>(x->content);
    x->content = nullptr;
    N_VFreeEmpty(x);
  }

  static N_Vector clone(N_Vector w) noexcept {
    if (!w) return nullptr;
    N_Vector x = N_VNewEmpty(w->sunctx);
    if (!x) return nullptr;
    if (N_VCopyOps(w, x) != 0) {
      N_VFreeEmpty(x);
      return nullptr;
    }
    x->content = new (std::nothrow) Content<N>;
    if (!x->content) {
      N_VFreeEmpty(x);
      return nullptr;
    }
    return x;
  }

  static void space(N_Vector, sunindextype* lrw, sunindextype* liw) noexcept {
    *lrw = N;
    *liw = 0;
  }

  static realtype* get_array(N_Vector x) noexcept { return D<N>(x); }
  static sunindextype get_length(N_Vector) noexcept { return N; }
  static void* get_communicator(N_Vector) noexcept { return nullptr; }

  // ---- standard operations --------------------------------------------------------------
  // Results are computed into locals first: z may alias x or y.

  static void linear_sum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) noexcept {
    const double* xd = D<N>(x);
    const double* yd = D<N>(y);
    double r[N];
    for (int i = 0; i < N; ++i) r[i] = a * xd[i] + b * yd[i];
    double* zd = D<N>(z);
    for (int i = 0; i < N; ++i) zd[i] = r[i];
  }

  static void constant(realtype c, N_Vector z) noexcept {
    double* zd = D<N>(z);
    for (int i = 0; i < N; ++i) zd[i] = c;
  }

  static void prod(N_Vector x, N_Vector y, N_Vector z) noexcept {
    double r[N];
    for (int i = 0; i < N; ++i) r[i] = D<N>(x)[i] * D<N>(y)[i];
    for (int i = 0; i < N; ++i) D<N>(z)[i] = r[i];
  }

  static void div(N_Vector x, N_Vector y, N_Vector z) noexcept {
    double r[N];
    for (int i = 0; i < N; ++i) r[i] = D<N>(x)[i] / D<N>(y)[i];
    for (int i = 0; i < N; ++i) D<N>(z)[i] = r[i];
  }

  static void scale(realtype c, N_Vector x, N_Vector z) noexcept {
    double r[N];
    for (int i = 0; i < N; ++i) r[i] = c * D<N>(x)[i];
    for (int i = 0; i < N; ++i) D<N>(z)[i] = r[i];
  }

  static void abs_(N_Vector x, N_Vector z) noexcept {
    double r[N];
    for (int i = 0; i < N; ++i) r[i] = std::fabs(D<N>(x)[i]);
    for (int i = 0; i < N; ++i) D<N>(z)[i] = r[i];
  }

  static void inv(N_Vector x, N_Vector z) noexcept {
    double r[N];
    for (int i = 0; i < N; ++i) r[i] = 1.0 / D<N>(x)[i];
    for (int i = 0; i < N; ++i) D<N>(z)[i] = r[i];
  }

  static void add_const(N_Vector x, realtype b, N_Vector z) noexcept {
    double r[N];
    for (int i = 0; i < N; ++i) r[i] = D<N>(x)[i] + b;
    for (int i = 0; i < N; ++i) D<N>(z)[i] = r[i];
  }

  static realtype dot(N_Vector x, N_Vector y) noexcept {
    double s = D<N>(x)[0] * D<N>(y)[0];
    for (int i = 1; i < N; ++i) s += D<N>(x)[i] * D<N>(y)[i];
    return s;
  }

  static realtype max_norm(N_Vector x) noexcept {
    double m = std::fabs(D<N>(x)[0]);
    for (int i = 1; i < N; ++i) m = std::max(m, std::fabs(D<N>(x)[i]));
    return m;
  }

  static realtype wsqr_sum(N_Vector x, N_Vector w) noexcept {
    double s = 0.0;
    for (int i = 0; i < N; ++i) {
      const double p = D<N>(x)[i] * D<N>(w)[i];
      s += p * p;
    }
    return s;
  }

  static realtype wsqr_sum_mask(N_Vector x, N_Vector w, N_Vector id) noexcept {
    double s = 0.0;
    for (int i = 0; i < N; ++i)
      if (D<N>(id)[i] > 0.0) {
        const double p = D<N>(x)[i] * D<N>(w)[i];
        s += p * p;
      }
    return s;
  }

  static realtype wrms_norm(N_Vector x, N_Vector w) noexcept { return std::sqrt(wsqr_sum(x, w) / N); }

  static realtype wrms_norm_mask(N_Vector x, N_Vector w, N_Vector id) noexcept {
    return std::sqrt(wsqr_sum_mask(x, w, id) / N);
  }

  static realtype min_(N_Vector x) noexcept {
    double m = D<N>(x)[0];
    for (int i = 1; i < N; ++i) m = std::min(m, D<N>(x)[i]);
    return m;
  }

  static realtype wl2_norm(N_Vector x, N_Vector w) noexcept { return std::sqrt(wsqr_sum(x, w)); }

  static realtype l1_norm(N_Vector x) noexcept {
    double s = std::fabs(D<N>(x)[0]);
    for (int i = 1; i < N; ++i) s += std::fabs(D<N>(x)[i]);
    return s;
  }

  static void compare(realtype c, N_Vector x, N_Vector z) noexcept {
    double r[N];
    for (int i = 0; i < N; ++i) r[i] = std::fabs(D<N>(x)[i]) >= c ? 1.0 : 0.0;
    for (int i = 0; i < N; ++i) D<N>(z)[i] = r[i];
  }

  static booleantype inv_test(N_Vector x, N_Vector z) noexcept {
    booleantype no_zero = SUNTRUE;
    for (int i = 0; i < N; ++i) {
      if (D<N>(x)[i] == 0.0)
        no_zero = SUNFALSE;
      else
        D<N>(z)[i] = 1.0 / D<N>(x)[i];
    }
    return no_zero;
  }

  static booleantype constr_mask(N_Vector c, N_Vector x, N_Vector m) noexcept {
    bool violated = false;
    for (int i = 0; i < N; ++i) {
      const double ci = D<N>(c)[i], xi = D<N>(x)[i];
      D<N>(m)[i] = 0.0;
      if (ci == 0.0) continue;
      const bool test = (std::fabs(ci) > 1.5 && xi * ci <= 0.0) || (std::fabs(ci) > 0.5 && xi * ci < 0.0);
      if (test) {
        D<N>(m)[i] = 1.0;
        violated = true;
      }
    }
    return violated ? SUNFALSE : SUNTRUE;
  }

  static realtype min_quotient(N_Vector num, N_Vector denom) noexcept {
    double q = DBL_MAX;  // BIG_REAL of double precision SUNDIALS
    for (int i = 0; i < N; ++i)
      if (D<N>(denom)[i] != 0.0) q = std::min(q, D<N>(num)[i] / D<N>(denom)[i]);
    return q;
  }

  // ---- fused operations -----------------------------------------------------------------

  static int linear_combination(int nvec, realtype* c, N_Vector* X, N_Vector z) noexcept {
    double r[N] = {};
    for (int i = 0; i < nvec; ++i) {
      const double* xd = D<N>(X[i]);
      for (int k = 0; k < N; ++k) r[k] += c[i] * xd[k];
    }
    for (int k = 0; k < N; ++k) D<N>(z)[k] = r[k];
    return 0;
  }

  static int scale_add_multi(int nvec, realtype* a, N_Vector x, N_Vector* Y, N_Vector* Z) noexcept {
    double xv[N];
    for (int k = 0; k < N; ++k) xv[k] = D<N>(x)[k];
    for (int i = 0; i < nvec; ++i) {
      const double* yd = D<N>(Y[i]);
      double r[N];
      for (int k = 0; k < N; ++k) r[k] = a[i] * xv[k] + yd[k];
      double* zd = D<N>(Z[i]);
      for (int k = 0; k < N; ++k) zd[k] = r[k];
    }
    return 0;
  }

  static int dot_prod_multi(int nvec, N_Vector x, N_Vector* Y, realtype* d) noexcept {
    for (int i = 0; i < nvec; ++i) d[i] = dot(x, Y[i]);
    return 0;
  }

  // ---- vector-array operations ----------------------------------------------------------

  static int linear_sum_array(int nvec, realtype a, N_Vector* X, realtype b, N_Vector* Y, N_Vector* Z) noexcept {
    for (int i = 0; i < nvec; ++i) linear_sum(a, X[i], b, Y[i], Z[i]);
    return 0;
  }

  static int scale_array(int nvec, realtype* c, N_Vector* X, N_Vector* Z) noexcept {
    for (int i = 0; i < nvec; ++i) scale(c[i], X[i], Z[i]);
    return 0;
  }

  static int const_array(int nvec, realtype c, N_Vector* Z) noexcept {
    for (int i = 0; i < nvec; ++i) constant(c, Z[i]);
    return 0;
  }

  static int wrms_norm_array(int nvec, N_Vector* X, N_Vector* W, realtype* nrm) noexcept {
    for (int i = 0; i < nvec; ++i) nrm[i] = wrms_norm(X[i], W[i]);
    return 0;
  }

  static int wrms_norm_mask_array(int nvec, N_Vector* X, N_Vector* W, N_Vector id, realtype* nrm) noexcept {
    for (int i = 0; i < nvec; ++i) nrm[i] = wrms_norm_mask(X[i], W[i], id);
    return 0;
  }

  static int scale_add_multi_array(int nvec, int nsum, realtype* a, N_Vector* X, N_Vector** Y, N_Vector** Z) noexcept {
    for (int i = 0; i < nvec; ++i) {
      double xv[N];
      for (int k = 0; k < N; ++k) xv[k] = D<N>(X[i])[k];
      for (int j = 0; j < nsum; ++j) {
        const double* yd = D<N>(Y[j][i]);
        double r[N];
        for (int k = 0; k < N; ++k) r[k] = a[j] * xv[k] + yd[k];
        double* zd = D<N>(Z[j][i]);
        for (int k = 0; k < N; ++k) zd[k] = r[k];
      }
    }
    return 0;
  }

  static int linear_combination_array(int nvec, int nsum, realtype* c, N_Vector** X, N_Vector* Z) noexcept {
    for (int j = 0; j < nvec; ++j) {
      double r[N] = {};
      for (int i = 0; i < nsum; ++i)
        for (int k = 0; k < N; ++k) r[k] += c[i] * D<N>(X[i][j])[k];
      for (int k = 0; k < N; ++k) D<N>(Z[j])[k] = r[k];
    }
    return 0;
  }

  static void set_ops(N_Vector_Ops ops) {
    ops->nvgetvectorid = get_id;
    ops->nvclone = clone;
    ops->nvcloneempty = clone;  // the storage is inline: an "empty" clone is a full one
    ops->nvdestroy = destroy;
    ops->nvspace = space;
    ops->nvgetarraypointer = get_array;
    ops->nvgetcommunicator = get_communicator;
    ops->nvgetlength = get_length;
    ops->nvgetlocallength = get_length;

    ops->nvlinearsum = linear_sum;
    ops->nvconst = constant;
    ops->nvprod = prod;
    ops->nvdiv = div;
    ops->nvscale = scale;
    ops->nvabs = abs_;
    ops->nvinv = inv;
    ops->nvaddconst = add_const;
    ops->nvdotprod = dot;
    ops->nvmaxnorm = max_norm;
    ops->nvwrmsnorm = wrms_norm;
    ops->nvwrmsnormmask = wrms_norm_mask;
    ops->nvmin = min_;
    ops->nvwl2norm = wl2_norm;
    ops->nvl1norm = l1_norm;
    ops->nvcompare = compare;
    ops->nvinvtest = inv_test;
    ops->nvconstrmask = constr_mask;
    ops->nvminquotient = min_quotient;

    ops->nvlinearcombination = linear_combination;
    ops->nvscaleaddmulti = scale_add_multi;
    ops->nvdotprodmulti = dot_prod_multi;

    ops->nvlinearsumvectorarray = linear_sum_array;
    ops->nvscalevectorarray = scale_array;
    ops->nvconstvectorarray = const_array;
    ops->nvwrmsnormvectorarray = wrms_norm_array;
    ops->nvwrmsnormmaskvectorarray = wrms_norm_mask_array;
    ops->nvscaleaddmultivectorarray = scale_add_multi_array;
    ops->nvlinearcombinationvectorarray = linear_combination_array;

    ops->nvdotprodlocal = dot;
    ops->nvmaxnormlocal = max_norm;
    ops->nvminlocal = min_;
    ops->nvl1normlocal = l1_norm;
    ops->nvinvtestlocal = inv_test;
    ops->nvconstrmasklocal = constr_mask;
    ops->nvminquotientlocal = min_quotient;
    ops->nvwsqrsumlocal = wsqr_sum;
    ops->nvwsqrsummasklocal = wsqr_sum_mask;
  }
};

// The length of a vector made here (0: not one of ours).
int fixed_length(N_Vector v) {
  if (!v || !v->ops) return 0;
  if (v->ops->nvlinearsum == Ops<2>::linear_sum) return 2;
  if (v->ops->nvlinearsum == Ops<4>::linear_sum) return 4;
  return 0;
}

constexpr int n = 2;
inline double* D(N_Vector x) { return D<2>(x); }

// ---- the 2x2 direct linear solver ----------------------------------------------------

// LU factors with partial pivoting of [[a00 a01] [a10 a11]]: rows swapped when `swap`.
struct alignas(64) Dense2 {
  double l10 = 0, u00 = 1, u01 = 0, u11 = 1;
  bool swap = false;
};

SUNLinearSolver_Type ls_type(SUNLinearSolver) noexcept { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID ls_id(SUNLinearSolver) noexcept { return SUNLINEARSOLVER_CUSTOM; }
int ls_initialize(SUNLinearSolver) noexcept { return SUNLS_SUCCESS; }

int ls_setup(SUNLinearSolver S, SUNMatrix A) noexcept {
  if (!A || SUNMatGetID(A) != SUNMATRIX_DENSE || SUNDenseMatrix_Rows(A) != n ||
      SUNDenseMatrix_Columns(A) != n)
    return SUNLS_ILL_INPUT;
  const double* a = SUNDenseMatrix_Data(A);  // column-major
  double a00 = a[0], a10 = a[1], a01 = a[2], a11 = a[3];
  auto* f = static_cast<Dense2*>(S->content);
  f->swap = std::fabs(a10) > std::fabs(a00);
  if (f->swap) {
    std::swap(a00, a10);
    std::swap(a01, a11);
  }
  if (a00 == 0.0) return SUNLS_LUFACT_FAIL;
  f->u00 = a00;
  f->u01 = a01;
  f->l10 = a10 / a00;
  f->u11 = a11 - f->l10 * a01;
  if (f->u11 == 0.0) return SUNLS_LUFACT_FAIL;
  return SUNLS_SUCCESS;
}

int ls_solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, realtype) noexcept {
  const auto* f = static_cast<const Dense2*>(S->content);
  double b0 = D(b)[0], b1 = D(b)[1];
  if (f->swap) std::swap(b0, b1);
  const double z1 = b1 - f->l10 * b0;
  const double x1 = z1 / f->u11;
  const double x0 = (b0 - f->u01 * x1) / f->u00;
  D(x)[0] = x0;
  D(x)[1] = x1;
  return SUNLS_SUCCESS;
}

sunindextype ls_last_flag(SUNLinearSolver) noexcept { return 0; }

int ls_space(SUNLinearSolver, long* lrw, long* liw) noexcept {
  *lrw = 4;
  *liw = 1;
  return SUNLS_SUCCESS;
}

int ls_free(SUNLinearSolver S) noexcept {
  if (!S) return SUNLS_SUCCESS;
  delete static_cast<Dense2*>(S->content);
  S->content = nullptr;
  SUNLinSolFreeEmpty(S);
  return SUNLS_SUCCESS;
}

// ---- the 4x4 direct linear solver (the state with the two activations) ------------------

// LU factors with partial pivoting (Doolittle, row interchanges in perm), column-major.
struct alignas(64) Dense4 {
  double lu[16] = {};
  int perm[4] = {0, 1, 2, 3};
};

int ls4_setup(SUNLinearSolver S, SUNMatrix A) noexcept {
  constexpr int m = 4;
  if (!A || SUNMatGetID(A) != SUNMATRIX_DENSE || SUNDenseMatrix_Rows(A) != m ||
      SUNDenseMatrix_Columns(A) != m)
    return SUNLS_ILL_INPUT;
  auto* f = static_cast<Dense4*>(S->content);
  const double* a = SUNDenseMatrix_Data(A);
  double* lu = f->lu;
  for (int k = 0; k < m * m; ++k) lu[k] = a[k];
  auto at = [lu](int r, int c) -> double& { return lu[c * m + r]; };
  for (int k = 0; k < m; ++k) f->perm[k] = k;
  for (int k = 0; k < m; ++k) {
    int p = k;
    for (int r = k + 1; r < m; ++r)
      if (std::fabs(at(r, k)) > std::fabs(at(p, k))) p = r;
    if (at(p, k) == 0.0) return SUNLS_LUFACT_FAIL;
    if (p != k) {
      for (int c = 0; c < m; ++c) std::swap(at(p, c), at(k, c));
      std::swap(f->perm[p], f->perm[k]);
    }
    for (int r = k + 1; r < m; ++r) {
      at(r, k) /= at(k, k);
      for (int c = k + 1; c < m; ++c) at(r, c) -= at(r, k) * at(k, c);
    }
  }
  return SUNLS_SUCCESS;
}

int ls4_solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, realtype) noexcept {
  constexpr int m = 4;
  const auto* f = static_cast<const Dense4*>(S->content);
  const double* lu = f->lu;
  auto at = [lu](int r, int c) { return lu[c * m + r]; };
  double z[m];
  for (int r = 0; r < m; ++r) z[r] = D<4>(b)[f->perm[r]];  // x may alias b
  for (int r = 0; r < m; ++r)
    for (int c = 0; c < r; ++c) z[r] -= at(r, c) * z[c];
  for (int r = m - 1; r >= 0; --r) {
    for (int c = r + 1; c < m; ++c) z[r] -= at(r, c) * z[c];
    z[r] /= at(r, r);
  }
  for (int r = 0; r < m; ++r) D<4>(x)[r] = z[r];
  return SUNLS_SUCCESS;
}

int ls4_space(SUNLinearSolver, long* lrw, long* liw) noexcept {
  *lrw = 16;
  *liw = 4;
  return SUNLS_SUCCESS;
}

int ls4_free(SUNLinearSolver S) noexcept {
  if (!S) return SUNLS_SUCCESS;
  delete static_cast<Dense4*>(S->content);
  S->content = nullptr;
  SUNLinSolFreeEmpty(S);
  return SUNLS_SUCCESS;
}

// ---- the fixed-point nonlinear solver --------------------------------------------------

struct alignas(64) FixedPoint {
  FixedRhs rhs = nullptr;
  void* data = nullptr;
  N_Vector delta = nullptr;
  SUNNonlinSolConvTestFn ctest = nullptr;
  void* ctest_data = nullptr;
  int maxiters = 3;
  int curiter = 0;
  long niters = 0;      // of the last solve (CVODE adds them up)
  long nconvfails = 0;  // of the last solve
};

FixedPoint* FP(SUNNonlinearSolver S) { return static_cast<FixedPoint*>(S->content); }

SUNNonlinearSolver_Type fp_type(SUNNonlinearSolver) noexcept { return SUNNONLINEARSOLVER_FIXEDPOINT; }
int fp_initialize(SUNNonlinearSolver) noexcept { return SUN_NLS_SUCCESS; }
int fp_set_sys(SUNNonlinearSolver, SUNNonlinSolSysFn) noexcept { return SUN_NLS_SUCCESS; }

int fp_set_ctest(SUNNonlinearSolver S, SUNNonlinSolConvTestFn f, void* data) noexcept {
  if (!f) return SUN_NLS_ILL_INPUT;
  FP(S)->ctest = f;
  FP(S)->ctest_data = data;
  return SUN_NLS_SUCCESS;
}

int fp_set_maxiters(SUNNonlinearSolver S, int maxiters) noexcept {
  if (maxiters < 1) return SUN_NLS_ILL_INPUT;
  FP(S)->maxiters = maxiters;
  return SUN_NLS_SUCCESS;
}

int fp_num_iters(SUNNonlinearSolver S, long* count) noexcept {
  *count = FP(S)->niters;
  return SUN_NLS_SUCCESS;
}
int fp_cur_iter(SUNNonlinearSolver S, int* i) noexcept {
  *i = FP(S)->curiter;
  return SUN_NLS_SUCCESS;
}
int fp_num_conv_fails(SUNNonlinearSolver S, long* count) noexcept {
  *count = FP(S)->nconvfails;
  return SUN_NLS_SUCCESS;
}

// y0: the predicted state zn[0]; ycor: the correction, on input the initial guess.
template <int N>
int fp_solve(SUNNonlinearSolver S, N_Vector y0, N_Vector ycor, N_Vector w, realtype tol,
             booleantype, void* cvode_mem) noexcept {
  FixedPoint& fp = *FP(S);
  fp.niters = 0;
  fp.nconvfails = 0;
  if (!fp.ctest || !fp.rhs) return SUN_NLS_MEM_NULL;
  realtype tcur = 0, gamma = 0, rl1 = 0;
  N_Vector ypred = nullptr, yn = nullptr, fn = nullptr, zn1 = nullptr;
  void* user_data = nullptr;
  if (CVodeGetNonlinearSystemData(cvode_mem, &tcur, &ypred, &yn, &fn, &gamma, &rl1, &zn1, &user_data) !=
      CV_SUCCESS)
    return SUN_NLS_MEM_NULL;
  const double* yp = D<N>(y0);
  const double* z1 = D<N>(zn1);
  double* c = D<N>(ycor);
  double* d = D<N>(fp.delta);
  for (fp.curiter = 0; fp.curiter < fp.maxiters; ++fp.curiter) {
    double y[N];
    for (int i = 0; i < N; ++i) y[i] = yp[i] + c[i];
    double f[N];
    const int r = fp.rhs(tcur, y, f, fp.data);
    if (r < 0) return CV_RHSFUNC_FAIL;
    if (r > 0) {
      ++fp.nconvfails;
      return SUN_NLS_CONV_RECVR;
    }
    for (int i = 0; i < N; ++i) {
      const double g = gamma * f[i] - rl1 * z1[i];
      d[i] = g - c[i];
      c[i] = g;
    }
    ++fp.niters;
    const int t = fp.ctest(S, ycor, fp.delta, tol, w, fp.ctest_data);
    if (t == SUN_NLS_SUCCESS) return SUN_NLS_SUCCESS;
    if (t != SUN_NLS_CONTINUE) {
      ++fp.nconvfails;
      return t;
    }
  }
  ++fp.nconvfails;
  return SUN_NLS_CONV_RECVR;
}

int fp_free(SUNNonlinearSolver S) noexcept {
  if (!S) return SUN_NLS_SUCCESS;
  if (auto* fp = FP(S)) {
    if (fp->delta) N_VDestroy(fp->delta);
    delete fp;
  }
  S->content = nullptr;
  SUNNonlinSolFreeEmpty(S);
  return SUN_NLS_SUCCESS;
}

}  // namespace

SUNNonlinearSolver new_cvode_fixed_point_solver(SUNContext ctx, N_Vector tmpl, FixedRhs rhs, void* data) {
  const int len = fixed_length(tmpl);
  if (len == 0 || !rhs) return nullptr;
  SUNNonlinearSolver S = SUNNonlinSolNewEmpty(ctx);
  if (!S) return nullptr;
  S->ops->gettype = fp_type;
  S->ops->initialize = fp_initialize;
  S->ops->solve = len == 2 ? fp_solve<2> : fp_solve<4>;
  S->ops->free = fp_free;
  S->ops->setsysfn = fp_set_sys;
  S->ops->setctestfn = fp_set_ctest;
  S->ops->setmaxiters = fp_set_maxiters;
  S->ops->getnumiters = fp_num_iters;
  S->ops->getcuriter = fp_cur_iter;
  S->ops->getnumconvfails = fp_num_conv_fails;
  auto* fp = new (std::nothrow) FixedPoint;
  if (!fp) {
    SUNNonlinSolFreeEmpty(S);
    return nullptr;
  }
  S->content = fp;
  fp->rhs = rhs;
  fp->data = data;
  fp->delta = N_VClone(tmpl);
  if (!fp->delta) {
    fp_free(S);
    return nullptr;
  }
  return S;
}

SUNLinearSolver new_dense2_solver(SUNContext ctx) {
  SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
  if (!S) return nullptr;
  S->ops->gettype = ls_type;
  S->ops->getid = ls_id;
  S->ops->initialize = ls_initialize;
  S->ops->setup = ls_setup;
  S->ops->solve = ls_solve;
  S->ops->lastflag = ls_last_flag;
  S->ops->space = ls_space;
  S->ops->free = ls_free;
  S->content = new (std::nothrow) Dense2;
  if (!S->content) {
    SUNLinSolFreeEmpty(S);
    return nullptr;
  }
  return S;
}

SUNLinearSolver new_dense4_solver(SUNContext ctx) {
  SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
  if (!S) return nullptr;
  S->ops->gettype = ls_type;
  S->ops->getid = ls_id;
  S->ops->initialize = ls_initialize;
  S->ops->setup = ls4_setup;
  S->ops->solve = ls4_solve;
  S->ops->lastflag = ls_last_flag;
  S->ops->space = ls4_space;
  S->ops->free = ls4_free;
  S->content = new (std::nothrow) Dense4;
  if (!S->content) {
    SUNLinSolFreeEmpty(S);
    return nullptr;
  }
  return S;
}

namespace {
template <int N>
N_Vector new_vector(SUNContext ctx) {
  N_Vector x = N_VNewEmpty(ctx);
  if (!x) return nullptr;
  Ops<N>::set_ops(x->ops);
  x->content = new (std::nothrow) Content<N>;
  if (!x->content) {
    N_VFreeEmpty(x);
    return nullptr;
  }
  return x;
}
}  // namespace

N_Vector new_fixed2_vector(SUNContext ctx) { return new_vector<2>(ctx); }
N_Vector new_fixed4_vector(SUNContext ctx) { return new_vector<4>(ctx); }

bool is_fixed2_vector(N_Vector v) { return fixed_length(v) == 2; }
bool is_fixed4_vector(N_Vector v) { return fixed_length(v) == 4; }

double* fixed2_data(N_Vector v) { return D<2>(v); }
double* fixed_data(N_Vector v) { return N_VGetArrayPointer(v); }

}  // namespace armfit::detail
