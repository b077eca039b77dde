// The fixed-size SUNDIALS objects of the simulator (src/simulate/sundials_fixed2.hpp): every
// N_Vector operation against its definition in the SUNDIALS documentation, and the 2x2
// linear solver against a direct solution; the length-4 vector and 4x4 solver likewise.
#include <catch2/catch.hpp>

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_nvector.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <array>
#include <memory>
#include <type_traits>

#include "simulate/sundials_fixed2.hpp"

namespace {

struct Context {
  SUNContext ctx = nullptr;
  Context() { REQUIRE(SUNContext_Create(nullptr, &ctx) == 0); }
  ~Context() { SUNContext_Free(&ctx); }
};

struct Vec {
  N_Vector v;
  explicit Vec(N_Vector x) : v(x) { REQUIRE(v != nullptr); }
  Vec(SUNContext ctx, double a, double b) : Vec(armfit::detail::new_fixed2_vector(ctx)) { set(a, b); }
  ~Vec() { N_VDestroy(v); }
  Vec(const Vec&) = delete;
  Vec& operator=(const Vec&) = delete;
  void set(double a, double b) {
    N_VGetArrayPointer(v)[0] = a;
    N_VGetArrayPointer(v)[1] = b;
  }
  double operator[](int i) const { return N_VGetArrayPointer(v)[i]; }
};

}  // namespace

TEST_CASE("simulator nvector: the length-2 vector implements SUNDIALS' operations") {
  Context c;
  Vec x(c.ctx, 3.0, -4.0), y(c.ctx, 0.5, 2.0), z(c.ctx, 0, 0), w(c.ctx, 0.25, 0.5);
  CHECK(armfit::detail::is_fixed2_vector(x.v));
  CHECK(N_VGetLength(x.v) == 2);
  CHECK(N_VGetVectorID(x.v) == SUNDIALS_NVEC_CUSTOM);
  {
    Vec cl(N_VClone(x.v));
    CHECK(armfit::detail::is_fixed2_vector(cl.v));
    CHECK(N_VGetArrayPointer(cl.v) != N_VGetArrayPointer(x.v));
  }

  N_VLinearSum(2.0, x.v, -1.0, y.v, z.v);
  CHECK(z[0] == 5.5);
  CHECK(z[1] == -10.0);
  N_VLinearSum(1.0, x.v, 1.0, z.v, z.v);  // z may alias an operand
  CHECK(z[0] == 8.5);
  N_VConst(1.5, z.v);
  CHECK((z[0] == 1.5 && z[1] == 1.5));
  N_VProd(x.v, y.v, z.v);
  CHECK((z[0] == 1.5 && z[1] == -8.0));
  N_VDiv(x.v, y.v, z.v);
  CHECK((z[0] == 6.0 && z[1] == -2.0));
  N_VScale(-2.0, x.v, z.v);
  CHECK((z[0] == -6.0 && z[1] == 8.0));
  N_VAbs(x.v, z.v);
  CHECK((z[0] == 3.0 && z[1] == 4.0));
  N_VInv(y.v, z.v);
  CHECK((z[0] == 2.0 && z[1] == 0.5));
  N_VAddConst(x.v, 1.0, z.v);
  CHECK((z[0] == 4.0 && z[1] == -3.0));
  CHECK(N_VDotProd(x.v, y.v) == Approx(-6.5));
  CHECK(N_VMaxNorm(x.v) == 4.0);
  CHECK(N_VWrmsNorm(x.v, w.v) == Approx(std::sqrt((0.75 * 0.75 + 2.0 * 2.0) / 2)));
  CHECK(N_VWL2Norm(x.v, w.v) == Approx(std::sqrt(0.75 * 0.75 + 2.0 * 2.0)));
  CHECK(N_VL1Norm(x.v) == 7.0);
  CHECK(N_VMin(x.v) == -4.0);
  {
    Vec id(c.ctx, 1.0, 0.0);  // mask: only the first component
    CHECK(N_VWrmsNormMask(x.v, w.v, id.v) == Approx(std::sqrt(0.75 * 0.75 / 2)));
  }
  N_VCompare(3.5, x.v, z.v);
  CHECK((z[0] == 0.0 && z[1] == 1.0));
  {
    Vec zero(c.ctx, 0.0, 2.0);
    z.set(7, 7);
    CHECK(N_VInvTest(zero.v, z.v) == SUNFALSE);
    CHECK(z[1] == 0.5);
    CHECK(N_VInvTest(y.v, z.v) == SUNTRUE);
  }
  {
    Vec cons(c.ctx, 2.0, -1.0), m(c.ctx, 0, 0);  // x0 > 0 wanted (met), x1 <= 0 wanted (met)
    CHECK(N_VConstrMask(cons.v, x.v, m.v) == SUNTRUE);
    cons.set(2.0, 1.0);  // x1 >= 0 wanted: violated
    CHECK(N_VConstrMask(cons.v, x.v, m.v) == SUNFALSE);
    CHECK((m[0] == 0.0 && m[1] == 1.0));
  }
  CHECK(N_VMinQuotient(x.v, y.v) == -2.0);

  // Fused and vector-array operations.
  double cf[3] = {1.0, -2.0, 0.5};
  N_Vector X[3] = {x.v, y.v, w.v};
  REQUIRE(N_VLinearCombination(3, cf, X, z.v) == 0);
  CHECK(z[0] == Approx(3.0 - 1.0 + 0.125));
  CHECK(z[1] == Approx(-4.0 - 4.0 + 0.25));
  Vec a(c.ctx, 0, 0), b(c.ctx, 0, 0);
  N_Vector Y[2] = {y.v, w.v}, Z[2] = {a.v, b.v};
  REQUIRE(N_VScaleAddMulti(2, cf, x.v, Y, Z) == 0);
  CHECK((a[0] == 3.5 && a[1] == -2.0));
  CHECK((b[0] == -5.75 && b[1] == 8.5));
  double dots[2];
  REQUIRE(N_VDotProdMulti(2, x.v, Y, dots) == 0);
  CHECK(dots[0] == Approx(-6.5));
  CHECK(dots[1] == Approx(-1.25));
  REQUIRE(N_VScaleVectorArray(2, cf, Y, Z) == 0);
  CHECK((a[0] == 0.5 && b[1] == -1.0));
  REQUIRE(N_VConstVectorArray(2, 9.0, Z) == 0);
  CHECK((a[1] == 9.0 && b[0] == 9.0));
  N_Vector Xs[2] = {x.v, x.v};
  REQUIRE(N_VLinearSumVectorArray(2, 1.0, Xs, 2.0, Y, Z) == 0);
  CHECK((a[0] == 4.0 && b[1] == -3.0));
  double nrm[2];
  N_Vector W[2] = {w.v, w.v};
  REQUIRE(N_VWrmsNormVectorArray(2, Xs, W, nrm) == 0);
  CHECK(nrm[1] == Approx(N_VWrmsNorm(x.v, w.v)));
}

TEST_CASE("simulator nvector: the 2x2 direct solver solves with pivoting") {
  Context c;
  SUNMatrix A = SUNDenseMatrix(2, 2, c.ctx);
  REQUIRE(A != nullptr);
  SUNLinearSolver S = armfit::detail::new_dense2_solver(c.ctx);
  REQUIRE(S != nullptr);
  CHECK(SUNLinSolGetType(S) == SUNLINEARSOLVER_DIRECT);
  Vec x(c.ctx, 0, 0), b(c.ctx, 1.0, 2.0);
  // [[1e-12, 1], [1, 1]] needs the row swap.
  SM_ELEMENT_D(A, 0, 0) = 1e-12;
  SM_ELEMENT_D(A, 0, 1) = 1.0;
  SM_ELEMENT_D(A, 1, 0) = 1.0;
  SM_ELEMENT_D(A, 1, 1) = 1.0;
  REQUIRE(SUNLinSolSetup(S, A) == SUNLS_SUCCESS);
  REQUIRE(SUNLinSolSolve(S, A, x.v, b.v, 0.0) == SUNLS_SUCCESS);
  CHECK(1e-12 * x[0] + x[1] == Approx(1.0));
  CHECK(x[0] + x[1] == Approx(2.0));
  // Singular: a recoverable setup failure.
  SM_ELEMENT_D(A, 0, 0) = 1.0;
  SM_ELEMENT_D(A, 0, 1) = 2.0;
  SM_ELEMENT_D(A, 1, 0) = 2.0;
  SM_ELEMENT_D(A, 1, 1) = 4.0;
  CHECK(SUNLinSolSetup(S, A) == SUNLS_LUFACT_FAIL);
  SUNLinSolFree(S);
  SUNMatDestroy(A);
}

TEST_CASE("simulator nvector: the length-4 vector and the 4x4 solver") {
  Context c;
  auto make = [&](std::array<double, 4> v) {
    N_Vector x = armfit::detail::new_fixed4_vector(c.ctx);
    REQUIRE(x != nullptr);
    for (int i = 0; i < 4; ++i) N_VGetArrayPointer(x)[i] = v[static_cast<std::size_t>(i)];
    return std::unique_ptr<std::remove_pointer_t<N_Vector>, void (*)(N_Vector)>(x, N_VDestroy);
  };
  auto x = make({3.0, -4.0, 0.25, 1.0}), y = make({0.5, 2.0, -1.0, 4.0}), z = make({0, 0, 0, 0}),
       w = make({0.25, 0.5, 2.0, 1.0});
  const double* zd = N_VGetArrayPointer(z.get());
  CHECK(armfit::detail::is_fixed4_vector(x.get()));
  CHECK_FALSE(armfit::detail::is_fixed2_vector(x.get()));
  CHECK(N_VGetLength(x.get()) == 4);
  {
    N_Vector cl = N_VClone(x.get());
    CHECK(armfit::detail::is_fixed4_vector(cl));
    N_VDestroy(cl);
  }
  N_VLinearSum(2.0, x.get(), -1.0, y.get(), z.get());
  CHECK((zd[0] == 5.5 && zd[1] == -10.0 && zd[2] == 1.5 && zd[3] == -2.0));
  CHECK(N_VDotProd(x.get(), y.get()) == 1.5 - 8.0 - 0.25 + 4.0);
  CHECK(N_VMaxNorm(x.get()) == 4.0);
  CHECK(N_VMin(x.get()) == -4.0);
  CHECK(N_VL1Norm(x.get()) == 8.25);
  // WRMS norm: sqrt(sum (x_i w_i)^2 / 4).
  CHECK(N_VWrmsNorm(x.get(), w.get()) == Approx(std::sqrt((0.5625 + 4.0 + 0.25 + 1.0) / 4)));
  double cs[3] = {1.0, -2.0, 0.5};
  N_Vector X[3] = {x.get(), y.get(), w.get()};
  REQUIRE(N_VLinearCombination(3, cs, X, z.get()) == 0);
  CHECK((zd[0] == 3.0 - 1.0 + 0.125 && zd[2] == 0.25 + 2.0 + 1.0 && zd[3] == 1.0 - 8.0 + 0.5));

  // A 4x4 system needing row interchanges, against its known solution.
  SUNMatrix A = SUNDenseMatrix(4, 4, c.ctx);
  SUNLinearSolver S = armfit::detail::new_dense4_solver(c.ctx);
  REQUIRE((A != nullptr && S != nullptr));
  const double M[4][4] = {{0, 2, 1, 0}, {1, 0, 0, 3}, {4, 1, -1, 0}, {0, 0, 2, 5}};
  const std::array<double, 4> sol{1.0, -2.0, 0.5, 3.0};
  std::array<double, 4> rhs{};
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) {
      SM_ELEMENT_D(A, r, k) = M[r][k];
      rhs[static_cast<std::size_t>(r)] += M[r][k] * sol[static_cast<std::size_t>(k)];
    }
  auto b = make(rhs), xs = make({0, 0, 0, 0});
  REQUIRE(SUNLinSolSetup(S, A) == SUNLS_SUCCESS);
  REQUIRE(SUNLinSolSolve(S, A, xs.get(), b.get(), 0.0) == SUNLS_SUCCESS);
  for (int i = 0; i < 4; ++i) CHECK(N_VGetArrayPointer(xs.get())[i] == Approx(sol[static_cast<std::size_t>(i)]).margin(1e-14));
  // Solving in place (x aliasing b).
  REQUIRE(SUNLinSolSolve(S, A, b.get(), b.get(), 0.0) == SUNLS_SUCCESS);
  CHECK(N_VGetArrayPointer(b.get())[3] == Approx(3.0));
  // Singular (row 4 twice row 2): a recoverable setup failure.
  for (int k = 0; k < 4; ++k) SM_ELEMENT_D(A, 3, k) = 2 * M[1][k];
  CHECK(SUNLinSolSetup(S, A) == SUNLS_LUFACT_FAIL);
  SUNLinSolFree(S);
  SUNMatDestroy(A);
}
