// Physics test: eq. 12 (uniform cylinder about one end + point load) against Table 2's listed J.
#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>

#include "armfit/inertia.hpp"
#include "table2.hpp"

namespace {

/// v rounded to 3 significant figures.
double round3(double v) {
  if (v == 0) return 0;
  const double e = std::floor(std::log10(std::fabs(v)));
  const double scale = std::pow(10.0, 2.0 - e);
  return std::round(v * scale) / scale;
}

bool same_to_3sf(double computed, double listed) {
  return std::fabs(round3(computed) - listed) <= 1e-9 * std::fabs(listed);
}

}  // namespace

TEST_CASE("inertia: eq. 12 by hand matches a direct cylinder + point-mass computation") {
  // An independent re-derivation for one subject: J_cyl = m (r^2/4 + l^2/3) about the end.
  const auto& p3 = armfit_test::table2(3);
  const double m = 1.88, r = 0.040, l = 0.380, dl = 0.330;
  for (double load : {0.0, 1.0, 2.0}) {
    const double expect = m * (r * r / 4 + l * l / 3) + load * dl * dl;
    CHECK(armfit::inertia_eq12(p3.arm, load) == Approx(expect).epsilon(1e-14));
  }
}

TEST_CASE("inertia: eq. 12 reproduces Table 2's J for P2, P3, P4 at 0 kg and every load of P3") {
  struct Case { int subject; int load; };
  for (const Case c : {Case{2, 0}, Case{3, 0}, Case{3, 1}, Case{3, 2}, Case{4, 0}}) {
    const auto& s = armfit_test::table2(c.subject);
    const double J = armfit::inertia_eq12(s.arm, static_cast<double>(c.load));
    const double listed = s.J[static_cast<std::size_t>(c.load)];
    INFO(s.name << " " << c.load << " kg: eq. 12 gives " << J << ", Table 2 lists " << listed);
    CHECK(same_to_3sf(J, listed));
  }
}

TEST_CASE("inertia: eq. 12 does NOT reproduce P1's listed J at 0 kg (known Table 2 inconsistency)") {
  // Documents the table: 0.0357 computed vs 0.0279 listed. If this starts to pass as equal, the
  // geometry or the formula has changed.
  const auto& p1 = armfit_test::table2(1);
  const double J = armfit::inertia_eq12(p1.arm, 0.0);
  std::cout << "inertia: P1 0 kg eq. 12 = " << J << " vs listed " << p1.J[0] << "\n";
  CHECK(round3(J) == Approx(0.0357).margin(1e-12));
  CHECK_FALSE(same_to_3sf(J, p1.J[0]));
  CHECK(std::fabs(J - p1.J[0]) / p1.J[0] > 0.2);
  // The other mismatches listed in the reading guide, for the record.
  CHECK_FALSE(same_to_3sf(armfit::inertia_eq12(p1.arm, 1.0), p1.J[1]));
  const auto& p2 = armfit_test::table2(2);
  CHECK_FALSE(same_to_3sf(armfit::inertia_eq12(p2.arm, 1.0), p2.J[1]));
  CHECK_FALSE(same_to_3sf(armfit::inertia_eq12(p2.arm, 2.0), p2.J[2]));
  const auto& p4 = armfit_test::table2(4);
  CHECK_FALSE(same_to_3sf(armfit::inertia_eq12(p4.arm, 1.0), p4.J[1]));
  CHECK_FALSE(same_to_3sf(armfit::inertia_eq12(p4.arm, 2.0), p4.J[2]));
}

TEST_CASE("inertia: a subject uses the listed J where given, eq. 12 elsewhere") {
  armfit::Subject s = armfit_test::subject(1);
  CHECK(s.J(0.0) == 0.0279);
  s.J_listed.erase(0.0);
  CHECK(s.J(0.0) == Approx(armfit::inertia_eq12(s.arm, 0.0)).epsilon(1e-15));
}
