#pragma once
// Beam cross-sections computed from their dimensions, and the isotropic material of a member.
// Local section axes: y and z span the section plane; the member axis is x. A section's second
// moments are given about its principal centroidal axes (y, z); `principal_angle` is the angle
// from the geometric axes used to state the dimensions to the principal y axis (non-zero only for
// unsymmetric shapes such as unequal angles), which the frame element adds to its orientation.
#include <string_view>

namespace seatsim {

// Isotropic elastic–perfectly plastic material.
struct Material {
  double youngs_modulus = 0.0;   // E, Pa
  double poisson_ratio = 0.0;    // nu, -
  double yield_strength = 0.0;   // sigma_y (tension = compression), Pa
  double density = 0.0;          // rho, kg/m^3
};

// G = E / (2 (1 + nu)), isotropic elasticity.
double shear_modulus(const Material& material);

enum class SectionShape { RoundTube, RectangularTube, SolidRound, SolidRectangle, Channel, Angle };

struct Section {
  SectionShape shape = SectionShape::SolidRound;
  double area = 0.0;              // A, m^2
  double second_moment_y = 0.0;   // Iy = ∫ z² dA about the principal y axis, m^4
  double second_moment_z = 0.0;   // Iz = ∫ y² dA about the principal z axis, m^4
  double torsion_constant = 0.0;  // J (St Venant; = polar moment only for circles), m^4
  double elastic_modulus_y = 0.0; // Iy / max|z|, m^3 (first-yield moment = sigma_y · this)
  double elastic_modulus_z = 0.0; // Iz / max|y|, m^3
  double plastic_modulus_y = 0.0; // Zy: fully plastic moment about y = sigma_y · Zy, m^3
  double plastic_modulus_z = 0.0; // Zz, m^3
  double principal_angle = 0.0;   // geometric y axis -> principal y axis, rad
  std::string_view torsion_source;  // where the J formula comes from
};

// Thin or thick circular tube, outside diameter d, wall t (t <= d/2). Closed forms
// (Roark, Formulas for Stress and Strain, 7th ed., Table A.1 and Table 10.1 case 10).
Section make_round_tube(double outside_diameter, double wall);
// Solid circle of diameter d (Roark Table A.1, Table 10.1 case 1).
Section make_solid_round(double diameter);
// Solid rectangle, width b along local y, height h along local z.
// J from Roark Table 10.1 case 4 (series fit, error < 4 % of the exact series, exact as b/h -> 0).
Section make_solid_rectangle(double width, double height);
// Rectangular tube, outside width b (along y), outside height h (along z), constant wall t.
// J by Bredt–Batho for a thin closed section (Roark Table 10.1 case 16).
Section make_rectangular_tube(double width, double height, double wall);
// Channel: web of height h along z and thickness tw, two flanges of width b along y (from the
// web's back) and thickness tf, opening towards +y. J = Σ b t³/3 (Roark Table 10.1 case 26).
Section make_channel(double height, double flange_width, double web_thickness, double flange_thickness);
// Angle: leg of length b1 along y, leg of length b2 along z, both of thickness t, heel at the
// origin. Principal axes are rotated (principal_angle). J = Σ b t³/3 (Roark Table 10.1 case 26).
Section make_angle(double leg_y, double leg_z, double thickness);

}  // namespace seatsim
