// Section properties against hand formulas and an independent numerical integration.
#include <gtest/gtest.h>

#include <cmath>

#include "math/types.hpp"
#include "seat/section.hpp"

namespace seatsim {
namespace section_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace section_test;
namespace section_test {

// Midpoint-rule integration over an annulus in polar coordinates: A, ∫z² dA, ∫|z| dA.
void integrate_annulus(double ro, double ri, double& area, double& izz, double& first_abs) {
  const int nr = 400, nt = 1440;
  area = izz = first_abs = 0.0;
  for (int i = 0; i < nr; ++i) {
    const double r = ri + (i + 0.5) * (ro - ri) / nr, dr = (ro - ri) / nr;
    for (int j = 0; j < nt; ++j) {
      const double t = (j + 0.5) * 2.0 * kPi / nt, da = r * dr * 2.0 * kPi / nt;
      const double z = r * std::sin(t);
      area += da;
      izz += z * z * da;
      first_abs += std::abs(z) * da;
    }
  }
}

TEST(Section, RoundTubeMatchesPolarIntegration) {
  const double d = 0.0254, t = 0.00165;  // 1 in x 0.065 in tube
  const Section s = make_round_tube(d, t);
  double a, i, q;
  integrate_annulus(0.5 * d, 0.5 * d - t, a, i, q);
  EXPECT_NEAR(s.area / a, 1.0, 1e-5);
  EXPECT_NEAR(s.second_moment_y / i, 1.0, 1e-5);
  EXPECT_NEAR(s.second_moment_z / i, 1.0, 1e-5);
  EXPECT_NEAR(s.plastic_modulus_y / q, 1.0, 1e-5);  // Z = ∫|z| dA (neutral axis at the centre)
  EXPECT_NEAR(s.torsion_constant / (2.0 * i), 1.0, 1e-5);  // J = polar moment = 2 I
  EXPECT_NEAR(s.elastic_modulus_y, s.second_moment_y / (0.5 * d), 1e-15);
}

TEST(Section, ThinRoundTubeApproachesThinWallFormulas) {
  // Thin-wall limits (Roark Table A.1): A = π Dm t, I = π Dm³ t / 8, Z = Dm² t, error O((t/D)²).
  const double d = 0.1, t = 0.0001, dm = d - t;
  const Section s = make_round_tube(d, t);
  EXPECT_NEAR(s.area / (kPi * dm * t), 1.0, 1e-6);
  EXPECT_NEAR(s.second_moment_y / (kPi * dm * dm * dm * t / 8.0), 1.0, 1e-5);
  EXPECT_NEAR(s.plastic_modulus_y / (dm * dm * t), 1.0, 1e-5);
}

TEST(Section, SolidRectangleMatchesHandFormulas) {
  const double b = 0.02, h = 0.05;  // width along y, height along z
  const Section s = make_solid_rectangle(b, h);
  EXPECT_NEAR(s.area, b * h, 1e-18);
  EXPECT_NEAR(s.second_moment_y / (b * h * h * h / 12.0), 1.0, 1e-12);
  EXPECT_NEAR(s.second_moment_z / (h * b * b * b / 12.0), 1.0, 1e-12);
  EXPECT_NEAR(s.elastic_modulus_y / (b * h * h / 6.0), 1.0, 1e-12);
  EXPECT_NEAR(s.plastic_modulus_y / (b * h * h / 4.0), 1.0, 1e-9);
  EXPECT_NEAR(s.plastic_modulus_z / (h * b * b / 4.0), 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(s.principal_angle, 0.0);
}

// Exact Saint-Venant torsion constant of a b x h rectangle (b <= h) by its series
// (Timoshenko & Goodier, Theory of Elasticity, §109):
// J = (h b³/3) [1 − (192/π⁵)(b/h) Σ_{n odd} tanh(nπh/2b)/n⁵].
double rectangle_torsion_series(double b, double h) {
  double sum = 0.0;
  for (int n = 1; n < 200; n += 2) sum += std::tanh(n * kPi * h / (2.0 * b)) / std::pow(n, 5);
  return h * b * b * b / 3.0 * (1.0 - 192.0 / std::pow(kPi, 5) * (b / h) * sum);
}

TEST(Section, SolidRectangleTorsionMatchesSaintVenantSeries) {
  // Roark's fit against the exact series; Roark quotes it within a few per cent, tighter for
  // slender rectangles.
  const double b = 0.01;
  for (double ratio : {1.0, 2.0, 4.0, 10.0}) {
    const double j = make_solid_rectangle(ratio * b, b).torsion_constant;
    EXPECT_NEAR(j / rectangle_torsion_series(b, ratio * b), 1.0, 5e-3) << "h/b = " << ratio;
  }
}

TEST(Section, RectangularTubeIsOuterMinusInnerRectangle) {
  const double b = 0.03, h = 0.05, t = 0.002, bi = b - 2 * t, hi = h - 2 * t;
  const Section s = make_rectangular_tube(b, h, t);
  EXPECT_NEAR(s.area / (b * h - bi * hi), 1.0, 1e-12);
  EXPECT_NEAR(s.second_moment_y / ((b * h * h * h - bi * hi * hi * hi) / 12.0), 1.0, 1e-12);
  EXPECT_NEAR(s.second_moment_z / ((h * b * b * b - hi * bi * bi * bi) / 12.0), 1.0, 1e-12);
  EXPECT_NEAR(s.plastic_modulus_y / ((b * h * h - bi * hi * hi) / 4.0), 1.0, 1e-9);
  EXPECT_NEAR(s.plastic_modulus_z / ((h * b * b - hi * bi * bi) / 4.0), 1.0, 1e-9);
  // Bredt: J = 4 Am² / ∮ds/t with the mid-line area and perimeter.
  const double am = (b - t) * (h - t);
  EXPECT_NEAR(s.torsion_constant / (4.0 * am * am * t / (2.0 * (b + h - 2 * t))), 1.0, 1e-12);
}

TEST(Section, ChannelStrongAxisMatchesHandFormulas) {
  const double h = 0.06, b = 0.03, tw = 0.003, tf = 0.004;
  const Section s = make_channel(h, b, tw, tf);
  // Strong axis (bending about y, symmetric): I = [b h³ − (b − tw)(h − 2tf)³]/12,
  // Z = b tf (h − tf) + tw (h − 2 tf)² / 4 (flanges' and web's first moments about mid-height).
  EXPECT_NEAR(s.second_moment_y / ((b * h * h * h - (b - tw) * std::pow(h - 2 * tf, 3)) / 12.0), 1.0, 1e-12);
  EXPECT_NEAR(s.plastic_modulus_y / (b * tf * (h - tf) + tw * (h - 2 * tf) * (h - 2 * tf) / 4.0), 1.0, 1e-9);
  EXPECT_NEAR(s.principal_angle, 0.0, 1e-12);
  EXPECT_NEAR(s.area, 2 * b * tf + (h - 2 * tf) * tw, 1e-15);
}

TEST(Section, EqualAngleHasPrincipalAxesAtFortyFiveDegrees) {
  const double b = 0.04, t = 0.004;
  const Section s = make_angle(b, b, t);
  // Hand calculation: two rectangles, leg 1 b x t, leg 2 t x (b − t).
  const double a1 = b * t, a2 = t * (b - t);
  const double y1 = b / 2, z1 = t / 2, y2 = t / 2, z2 = t + (b - t) / 2;
  const double a = a1 + a2, yc = (a1 * y1 + a2 * y2) / a, zc = (a1 * z1 + a2 * z2) / a;
  const double iy = b * t * t * t / 12 + a1 * (z1 - zc) * (z1 - zc) + t * std::pow(b - t, 3) / 12 + a2 * (z2 - zc) * (z2 - zc);
  const double iyz = a1 * (y1 - yc) * (z1 - zc) + a2 * (y2 - yc) * (z2 - zc);
  EXPECT_NEAR(std::abs(s.principal_angle), kPi / 4, 1e-12);
  // Principal values of the symmetric inertia tensor: iy ± |iyz| (equal legs: Iy = Iz).
  const double imax = iy + std::abs(iyz), imin = iy - std::abs(iyz);
  EXPECT_NEAR(std::max(s.second_moment_y, s.second_moment_z) / imax, 1.0, 1e-10);
  EXPECT_NEAR(std::min(s.second_moment_y, s.second_moment_z) / imin, 1.0, 1e-10);
  EXPECT_NEAR(s.torsion_constant, (2 * b - t) * t * t * t / 3, 1e-18);
}

TEST(Section, ShearModulusFromPoissonRatio) {
  const Material m{70e9, 0.25, 1e8, 2700};
  EXPECT_DOUBLE_EQ(shear_modulus(m), 28e9);  // E / 2(1 + ν) = 70 / 2.5
}

}  // namespace
}  // namespace seatsim
