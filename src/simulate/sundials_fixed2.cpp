#include "simulate/sundials_fixed2.hpp"

#include <cvode/cvode.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <new>

namespace armfit::detail {

namespace {

constexpr int n = 2;

struct Content {
  alignas(16) double v[n] = {0.0, 0.0};
};

inline double* D(N_Vector x) { return static_cast<Content*>(x->content)->v; }

// ---- constructors, destructor, utilities ----------------------------------------------

N_Vector_ID get_id(N_Vector) noexcept { return SUNDIALS_NVEC_CUSTOM; }

void destroy(N_Vector x) noexcept {
  if (!x) return;
  delete static_cast<Content*>(x->content);
  x->content = nullptr;
  N_VFreeEmpty(x);
}

N_Vector clone(N_Vector w) noexcept {
  if (!w) return nullptr;
  N_Vector x = N_VNewEmpty(w->sunctx);
  if (!x) return nullptr;
  if (N_VCopyOps(w, x) != 0) {
    N_VFreeEmpty(x);
    return nullptr;
  }
  x->content = new (std::nothrow) Content;
  if (!x->content) {
    N_VFreeEmpty(x);
    return nullptr;
  }
  return x;
}

void space(N_Vector, sunindextype* lrw, sunindextype* liw) noexcept {
  *lrw = n;
  *liw = 0;
}

realtype* get_array(N_Vector x) noexcept { return D(x); }
sunindextype get_length(N_Vector) noexcept { return n; }
void* get_communicator(N_Vector) noexcept { return nullptr; }

// ---- standard operations ----------------------------------------------------------------

void linear_sum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) noexcept {
  const double* xd = D(x);
  const double* yd = D(y);
  double* zd = D(z);
  const double z0 = a * xd[0] + b * yd[0];
  const double z1 = a * xd[1] + b * yd[1];
  zd[0] = z0;
  zd[1] = z1;
}

void constant(realtype c, N_Vector z) noexcept {
  double* zd = D(z);
  zd[0] = zd[1] = c;
}

void prod(N_Vector x, N_Vector y, N_Vector z) noexcept {
  double* zd = D(z);
  const double z0 = D(x)[0] * D(y)[0], z1 = D(x)[1] * D(y)[1];
  zd[0] = z0;
  zd[1] = z1;
}

void div(N_Vector x, N_Vector y, N_Vector z) noexcept {
  double* zd = D(z);
  const double z0 = D(x)[0] / D(y)[0], z1 = D(x)[1] / D(y)[1];
  zd[0] = z0;
  zd[1] = z1;
}

void scale(realtype c, N_Vector x, N_Vector z) noexcept {
  const double* xd = D(x);
  double* zd = D(z);
  const double z0 = c * xd[0], z1 = c * xd[1];
  zd[0] = z0;
  zd[1] = z1;
}

void abs_(N_Vector x, N_Vector z) noexcept {
  double* zd = D(z);
  const double z0 = std::fabs(D(x)[0]), z1 = std::fabs(D(x)[1]);
  zd[0] = z0;
  zd[1] = z1;
}

void inv(N_Vector x, N_Vector z) noexcept {
  double* zd = D(z);
  const double z0 = 1.0 / D(x)[0], z1 = 1.0 / D(x)[1];
  zd[0] = z0;
  zd[1] = z1;
}

void add_const(N_Vector x, realtype b, N_Vector z) noexcept {
  double* zd = D(z);
  const double z0 = D(x)[0] + b, z1 = D(x)[1] + b;
  zd[0] = z0;
  zd[1] = z1;
}

realtype dot(N_Vector x, N_Vector y) noexcept { return D(x)[0] * D(y)[0] + D(x)[1] * D(y)[1]; }

realtype max_norm(N_Vector x) noexcept { return std::max(std::fabs(D(x)[0]), std::fabs(D(x)[1])); }

realtype wsqr_sum(N_Vector x, N_Vector w) noexcept {
  const double a = D(x)[0] * D(w)[0], b = D(x)[1] * D(w)[1];
  return a * a + b * b;
}

realtype wsqr_sum_mask(N_Vector x, N_Vector w, N_Vector id) noexcept {
  double s = 0.0;
  for (int i = 0; i < n; ++i)
    if (D(id)[i] > 0.0) {
      const double p = D(x)[i] * D(w)[i];
      s += p * p;
    }
  return s;
}

realtype wrms_norm(N_Vector x, N_Vector w) noexcept { return std::sqrt(wsqr_sum(x, w) / n); }

realtype wrms_norm_mask(N_Vector x, N_Vector w, N_Vector id) noexcept {
  return std::sqrt(wsqr_sum_mask(x, w, id) / n);
}

realtype min_(N_Vector x) noexcept { return std::min(D(x)[0], D(x)[1]); }

realtype wl2_norm(N_Vector x, N_Vector w) noexcept { return std::sqrt(wsqr_sum(x, w)); }

realtype l1_norm(N_Vector x) noexcept { return std::fabs(D(x)[0]) + std::fabs(D(x)[1]); }

void compare(realtype c, N_Vector x, N_Vector z) noexcept {
  double* zd = D(z);
  const double z0 = std::fabs(D(x)[0]) >= c ? 1.0 : 0.0;
  const double z1 = std::fabs(D(x)[1]) >= c ? 1.0 : 0.0;
  zd[0] = z0;
  zd[1] = z1;
}

booleantype inv_test(N_Vector x, N_Vector z) noexcept {
  booleantype no_zero = SUNTRUE;
  for (int i = 0; i < n; ++i) {
    if (D(x)[i] == 0.0)
      no_zero = SUNFALSE;
    else
      D(z)[i] = 1.0 / D(x)[i];
  }
  return no_zero;
}

booleantype constr_mask(N_Vector c, N_Vector x, N_Vector m) noexcept {
  bool violated = false;
  for (int i = 0; i < n; ++i) {
    const double ci = D(c)[i], xi = D(x)[i];
    D(m)[i] = 0.0;
    if (ci == 0.0) continue;
    const bool test = (std::fabs(ci) > 1.5 && xi * ci <= 0.0) || (std::fabs(ci) > 0.5 && xi * ci < 0.0);
    if (test) {
      D(m)[i] = 1.0;
      violated = true;
    }
  }
  return violated ? SUNFALSE : SUNTRUE;
}

realtype min_quotient(N_Vector num, N_Vector denom) noexcept {
  double q = DBL_MAX;  // BIG_REAL of double precision SUNDIALS
  for (int i = 0; i < n; ++i)
    if (D(denom)[i] != 0.0) q = std::min(q, D(num)[i] / D(denom)[i]);
  return q;
}

// ---- fused operations ---------------------------------------------------------------------

int linear_combination(int nvec, realtype* c, N_Vector* X, N_Vector z) noexcept {
  double z0 = 0.0, z1 = 0.0;
  for (int i = 0; i < nvec; ++i) {
    const double* xd = D(X[i]);
    z0 += c[i] * xd[0];
    z1 += c[i] * xd[1];
  }
  D(z)[0] = z0;
  D(z)[1] = z1;
  return 0;
}

int scale_add_multi(int nvec, realtype* a, N_Vector x, N_Vector* Y, N_Vector* Z) noexcept {
  const double x0 = D(x)[0], x1 = D(x)[1];
  for (int i = 0; i < nvec; ++i) {
    const double* yd = D(Y[i]);
    double* zd = D(Z[i]);
    const double z0 = a[i] * x0 + yd[0], z1 = a[i] * x1 + yd[1];
    zd[0] = z0;
    zd[1] = z1;
  }
  return 0;
}

int dot_prod_multi(int nvec, N_Vector x, N_Vector* Y, realtype* d) noexcept {
  for (int i = 0; i < nvec; ++i) d[i] = dot(x, Y[i]);
  return 0;
}

// ---- vector-array operations ----------------------------------------------------------

int linear_sum_array(int nvec, realtype a, N_Vector* X, realtype b, N_Vector* Y, N_Vector* Z) noexcept {
  for (int i = 0; i < nvec; ++i) linear_sum(a, X[i], b, Y[i], Z[i]);
  return 0;
}

int scale_array(int nvec, realtype* c, N_Vector* X, N_Vector* Z) noexcept {
  for (int i = 0; i < nvec; ++i) scale(c[i], X[i], Z[i]);
  return 0;
}

int const_array(int nvec, realtype c, N_Vector* Z) noexcept {
  for (int i = 0; i < nvec; ++i) constant(c, Z[i]);
  return 0;
}

int wrms_norm_array(int nvec, N_Vector* X, N_Vector* W, realtype* nrm) noexcept {
  for (int i = 0; i < nvec; ++i) nrm[i] = wrms_norm(X[i], W[i]);
  return 0;
}

int wrms_norm_mask_array(int nvec, N_Vector* X, N_Vector* W, N_Vector id, realtype* nrm) noexcept {
  for (int i = 0; i < nvec; ++i) nrm[i] = wrms_norm_mask(X[i], W[i], id);
  return 0;
}

int scale_add_multi_array(int nvec, int nsum, realtype* a, N_Vector* X, N_Vector** Y, N_Vector** Z) noexcept {
  for (int i = 0; i < nvec; ++i) {
    const double x0 = D(X[i])[0], x1 = D(X[i])[1];
    for (int j = 0; j < nsum; ++j) {
      const double* yd = D(Y[j][i]);
      double* zd = D(Z[j][i]);
      const double z0 = a[j] * x0 + yd[0], z1 = a[j] * x1 + yd[1];
      zd[0] = z0;
      zd[1] = z1;
    }
  }
  return 0;
}

int linear_combination_array(int nvec, int nsum, realtype* c, N_Vector** X, N_Vector* Z) noexcept {
  for (int j = 0; j < nvec; ++j) {
    double z0 = 0.0, z1 = 0.0;
    for (int i = 0; i < nsum; ++i) {
      z0 += c[i] * D(X[i][j])[0];
      z1 += c[i] * D(X[i][j])[1];
    }
    D(Z[j])[0] = z0;
    D(Z[j])[1] = z1;
  }
  return 0;
}

void set_ops(N_Vector_Ops ops) {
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

// ---- the 2x2 direct linear solver ----------------------------------------------------

// LU factors with partial pivoting of [[a00 a01] [a10 a11]]: rows swapped when `swap`.
struct Dense2 {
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

// ---- the fixed-point nonlinear solver --------------------------------------------------

struct FixedPoint {
  Fixed2Rhs rhs = nullptr;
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
  const double* yp = D(y0);
  const double* z1 = D(zn1);
  double* c = D(ycor);
  double* d = D(fp.delta);
  for (fp.curiter = 0; fp.curiter < fp.maxiters; ++fp.curiter) {
    const double y[2] = {yp[0] + c[0], yp[1] + c[1]};
    double f[2];
    const int r = fp.rhs(tcur, y, f, fp.data);
    if (r < 0) return CV_RHSFUNC_FAIL;
    if (r > 0) {
      ++fp.nconvfails;
      return SUN_NLS_CONV_RECVR;
    }
    const double g0 = gamma * f[0] - rl1 * z1[0], g1 = gamma * f[1] - rl1 * z1[1];
    d[0] = g0 - c[0];
    d[1] = g1 - c[1];
    c[0] = g0;
    c[1] = g1;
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

SUNNonlinearSolver new_cvode_fixed_point_solver(SUNContext ctx, N_Vector tmpl, Fixed2Rhs rhs, void* data) {
  if (!is_fixed2_vector(tmpl) || !rhs) return nullptr;
  SUNNonlinearSolver S = SUNNonlinSolNewEmpty(ctx);
  if (!S) return nullptr;
  S->ops->gettype = fp_type;
  S->ops->initialize = fp_initialize;
  S->ops->solve = fp_solve;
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

N_Vector new_fixed2_vector(SUNContext ctx) {
  N_Vector x = N_VNewEmpty(ctx);
  if (!x) return nullptr;
  set_ops(x->ops);
  x->content = new (std::nothrow) Content;
  if (!x->content) {
    N_VFreeEmpty(x);
    return nullptr;
  }
  return x;
}

bool is_fixed2_vector(N_Vector v) { return v && v->ops && v->ops->nvlinearsum == linear_sum; }

double* fixed2_data(N_Vector v) { return D(v); }

}  // namespace armfit::detail
