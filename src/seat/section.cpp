#include "seat/section.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "math/types.hpp"

namespace seatsim {
namespace {

using Point = Eigen::Vector2d;           // (y, z) in the section plane, m
using Polygon = std::vector<Point>;      // convex, counter-clockwise

// Area integrals of a polygon about the origin by Green's theorem (shoelace forms).
struct PolygonIntegrals {
  double area = 0.0, first_y = 0.0, first_z = 0.0;  // A, ∫y dA, ∫z dA
  double yy = 0.0, zz = 0.0, yz = 0.0;              // ∫y² dA, ∫z² dA, ∫yz dA
};

PolygonIntegrals integrate_polygon(const Polygon& p) {
  PolygonIntegrals r;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point& a = p[i];
    const Point& b = p[(i + 1) % n];
    const double c = a.x() * b.y() - b.x() * a.y();
    r.area += 0.5 * c;
    r.first_y += (a.x() + b.x()) * c / 6.0;
    r.first_z += (a.y() + b.y()) * c / 6.0;
    r.yy += (a.x() * a.x() + a.x() * b.x() + b.x() * b.x()) * c / 12.0;
    r.zz += (a.y() * a.y() + a.y() * b.y() + b.y() * b.y()) * c / 12.0;
    r.yz += (a.x() * b.y() + 2.0 * a.x() * a.y() + 2.0 * b.x() * b.y() + b.x() * a.y()) * c / 24.0;
  }
  return r;
}

// Part of a convex polygon where n·p >= c (Sutherland–Hodgman against one half-plane).
Polygon clip_half_plane(const Polygon& p, const Point& n, double c) {
  Polygon out;
  const std::size_t m = p.size();
  for (std::size_t i = 0; i < m; ++i) {
    const Point& a = p[i];
    const Point& b = p[(i + 1) % m];
    const double da = n.dot(a) - c, db = n.dot(b) - c;
    if (da >= 0.0) out.push_back(a);
    if ((da >= 0.0) != (db >= 0.0)) out.push_back(a + (b - a) * (da / (da - db)));
  }
  return out;
}

Polygon rectangle(double y0, double z0, double y1, double z1) {
  return {Point(y0, z0), Point(y1, z0), Point(y1, z1), Point(y0, z1)};
}

// Plastic modulus about the axis perpendicular to unit normal n (stress varies along n):
// the plastic neutral axis n·p = c halves the area; Z = Σ|∫(n·p − c) dA|.
double plastic_modulus(const std::vector<Polygon>& parts, const Point& n, double area) {
  double lo = 1e300, hi = -1e300;
  for (const auto& p : parts)
    for (const auto& v : p) { lo = std::min(lo, n.dot(v)); hi = std::max(hi, n.dot(v)); }
  auto area_above = [&](double c) {
    double a = 0.0;
    for (const auto& p : parts) {
      const Polygon q = clip_half_plane(p, n, c);
      if (q.size() >= 3) a += integrate_polygon(q).area;
    }
    return a;
  };
  // Bisection: area_above decreases monotonically in c; 200 halvings reach machine precision.
  double a = lo, b = hi;
  for (int it = 0; it < 200 && b - a > 1e-15 * (hi - lo); ++it) {
    const double mid = 0.5 * (a + b);
    (area_above(mid) > 0.5 * area ? a : b) = mid;
  }
  const double c = 0.5 * (a + b);
  double z = 0.0;
  for (const auto& p : parts) {
    const Polygon up = clip_half_plane(p, n, c);
    const Polygon dn = clip_half_plane(p, -n, -c);
    if (up.size() >= 3) { const auto r = integrate_polygon(up); z += n.x() * r.first_y + n.y() * r.first_z - c * r.area; }
    if (dn.size() >= 3) { const auto r = integrate_polygon(dn); z -= n.x() * r.first_y + n.y() * r.first_z - c * r.area; }
  }
  return z;
}

// Section properties of a union of non-overlapping convex polygons: centroid, principal axes,
// elastic and plastic moduli. J is shape-specific and set by the caller.
Section polygon_section(SectionShape shape, const std::vector<Polygon>& parts) {
  PolygonIntegrals s;
  for (const auto& p : parts) {
    const auto r = integrate_polygon(p);
    s.area += r.area; s.first_y += r.first_y; s.first_z += r.first_z;
    s.yy += r.yy; s.zz += r.zz; s.yz += r.yz;
  }
  const Point centroid(s.first_y / s.area, s.first_z / s.area);
  // Parallel-axis shift to the centroid. Iyy_geo = ∫z², Izz_geo = ∫y² (bending about y, z).
  const double iy = s.zz - s.area * centroid.y() * centroid.y();
  const double iz = s.yy - s.area * centroid.x() * centroid.x();
  const double iyz = s.yz - s.area * centroid.x() * centroid.y();
  // Principal angle: product of inertia vanishes for tan 2θ = −2 Iyz / (Iy − Iz).
  const double theta = (std::abs(iyz) <= 1e-14 * (iy + iz)) ? 0.0 : 0.5 * std::atan2(-2.0 * iyz, iy - iz);
  const double c = std::cos(theta), sn = std::sin(theta);
  const Point ey(c, sn), ez(-sn, c);  // principal axes in geometric coordinates
  Section out;
  out.shape = shape;
  out.area = s.area;
  out.principal_angle = theta;
  out.second_moment_y = iy * c * c + iz * sn * sn - 2.0 * iyz * sn * c;
  out.second_moment_z = iz * c * c + iy * sn * sn + 2.0 * iyz * sn * c;
  double ymax = 0.0, zmax = 0.0;
  std::vector<Polygon> shifted = parts;
  for (auto& p : shifted)
    for (auto& v : p) {
      v -= centroid;
      ymax = std::max(ymax, std::abs(ey.dot(v)));
      zmax = std::max(zmax, std::abs(ez.dot(v)));
    }
  out.elastic_modulus_y = out.second_moment_y / zmax;
  out.elastic_modulus_z = out.second_moment_z / ymax;
  out.plastic_modulus_y = plastic_modulus(shifted, ez, s.area);
  out.plastic_modulus_z = plastic_modulus(shifted, ey, s.area);
  return out;
}

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

double shear_modulus(const Material& m) { return m.youngs_modulus / (2.0 * (1.0 + m.poisson_ratio)); }

Section make_round_tube(double d, double t) {
  require(d > 0.0 && t > 0.0 && t <= 0.5 * d, "round tube: need diameter > 0 and 0 < wall <= diameter/2");
  const double di = d - 2.0 * t;
  Section s;
  s.shape = SectionShape::RoundTube;
  s.area = kPi / 4.0 * (d * d - di * di);
  s.second_moment_y = s.second_moment_z = kPi / 64.0 * (std::pow(d, 4) - std::pow(di, 4));
  s.torsion_constant = 2.0 * s.second_moment_y;  // polar moment, exact for a circular tube
  s.elastic_modulus_y = s.elastic_modulus_z = s.second_moment_y / (0.5 * d);
  s.plastic_modulus_y = s.plastic_modulus_z = (std::pow(d, 3) - std::pow(di, 3)) / 6.0;
  s.torsion_source = "Roark 7th ed. Table 10.1 case 10 (hollow circle, J = polar moment)";
  return s;
}

Section make_solid_round(double d) {
  require(d > 0.0, "solid round: need diameter > 0");
  Section s = make_round_tube(d, 0.5 * d);
  s.shape = SectionShape::SolidRound;
  s.torsion_source = "Roark 7th ed. Table 10.1 case 1 (solid circle, J = polar moment)";
  return s;
}

Section make_solid_rectangle(double b, double h) {
  require(b > 0.0 && h > 0.0, "solid rectangle: need width, height > 0");
  Section s = polygon_section(SectionShape::SolidRectangle, {rectangle(0.0, 0.0, b, h)});
  const double a = 0.5 * std::max(b, h), c = 0.5 * std::min(b, h);  // half sides, a >= c
  s.torsion_constant = a * c * c * c * (16.0 / 3.0 - 3.36 * (c / a) * (1.0 - std::pow(c / a, 4) / 12.0));
  s.torsion_source = "Roark 7th ed. Table 10.1 case 4 (solid rectangle)";
  return s;
}

Section make_rectangular_tube(double b, double h, double t) {
  require(b > 0.0 && h > 0.0 && t > 0.0 && 2.0 * t < std::min(b, h),
          "rectangular tube: need width, height > 0 and 0 < 2 wall < min(width, height)");
  // Four wall rectangles (non-overlapping): bottom, top, left, right.
  Section s = polygon_section(SectionShape::RectangularTube,
                              {rectangle(0.0, 0.0, b, t), rectangle(0.0, h - t, b, h),
                               rectangle(0.0, t, t, h - t), rectangle(b - t, t, b, h - t)});
  const double am = (b - t) * (h - t), pm = 2.0 * ((b - t) + (h - t));  // mid-line area, perimeter
  s.torsion_constant = 4.0 * am * am * t / pm;
  s.torsion_source = "Roark 7th ed. Table 10.1 case 16 (Bredt-Batho, constant wall)";
  return s;
}

Section make_channel(double h, double b, double tw, double tf) {
  require(h > 0.0 && b > tw && tw > 0.0 && tf > 0.0 && 2.0 * tf < h, "channel: inconsistent dimensions");
  Section s = polygon_section(SectionShape::Channel,
                              {rectangle(0.0, 0.0, tw, h), rectangle(tw, 0.0, b, tf), rectangle(tw, h - tf, b, h)});
  // Thin open section: mid-line lengths of web and flanges.
  s.torsion_constant = ((h - tf) * std::pow(tw, 3) + 2.0 * (b - 0.5 * tw) * std::pow(tf, 3)) / 3.0;
  s.torsion_source = "Roark 7th ed. Table 10.1 case 26 (thin open section, J = sum b t^3/3)";
  return s;
}

Section make_angle(double b1, double b2, double t) {
  require(b1 > t && b2 > t && t > 0.0, "angle: need legs longer than the thickness");
  Section s = polygon_section(SectionShape::Angle, {rectangle(0.0, 0.0, b1, t), rectangle(0.0, t, t, b2)});
  s.torsion_constant = ((b1 - 0.5 * t) + (b2 - 0.5 * t)) * std::pow(t, 3) / 3.0;
  s.torsion_source = "Roark 7th ed. Table 10.1 case 26 (thin open section, J = sum b t^3/3)";
  return s;
}

}  // namespace seatsim
