#include "restraint/belt_wrap.hpp"

#include <algorithm>
#include <cmath>

namespace seatsim {
namespace {

// 4-point Gauss-Legendre nodes and weights on [-1, 1] (Abramowitz & Stegun 25.4.30).
constexpr double kGlNode[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
constexpr double kGlWeight[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
// Panel width of the composite rule: a quarter turn of the cut circle. The integrand
// |sin(psi) u + cos(psi) v| is smooth and pi-periodic, so 4 nodes per pi/4 give ~1e-9 relative
// error for torso ellipsoid aspect ratios up to 3 (checked in belt_wrap_test against 2000 panels).
constexpr double kPanel = kPi / 4.0;

}  // namespace

Vec3 ellipsoid_center_world(const BeltEllipsoid& e, const RestraintBodyMotion& body) {
  return body.position + body.rotation * e.center;
}

Vec3 body_point_velocity(const RestraintBodyMotion& body, const Vec3& x) {
  return body.velocity + body.angular_velocity.cross(x - body.position);
}

double ellipsoid_level(const BeltEllipsoid& e, const RestraintBodyMotion& body, const Vec3& x, Vec3* gradient) {
  const Vec3 local = body.rotation.transpose() * (x - ellipsoid_center_world(e, body));
  const Vec3 s = local.cwiseQuotient(e.semi_axes);
  const double r = s.norm();
  if (gradient != nullptr) {
    // d|s|/dx = R (s / a) / |s|
    *gradient = r > 0.0 ? Vec3(body.rotation * s.cwiseQuotient(e.semi_axes) / r) : Vec3(body.rotation.col(0));
  }
  return r - 1.0;
}

Vec3 ellipsoid_normal(const BeltEllipsoid& e, const RestraintBodyMotion& body, const Vec3& x) {
  const Vec3 local = body.rotation.transpose() * (x - ellipsoid_center_world(e, body));
  const Vec3 g = local.cwiseQuotient(e.semi_axes.cwiseProduct(e.semi_axes));
  const double n = g.norm();
  return n > 0.0 ? Vec3(body.rotation * g / n) : Vec3(body.rotation.col(0));
}

Vec3 belt_arc_point(const BeltPath& path, double psi) {
  return path.origin + path.rho * (-std::cos(psi) * path.u + std::sin(psi) * path.v);
}

Vec3 belt_arc_tangent(const BeltPath& path, double psi) {
  return path.rho * (std::sin(psi) * path.u + std::cos(psi) * path.v);
}

double belt_arc_length(const BeltPath& path, double a, double b) {
  if (!(b > a)) return 0.0;
  const double uu = path.u.squaredNorm();
  const double vv = path.v.squaredNorm();
  const double uv = path.u.dot(path.v);
  const int panels = std::max(1, static_cast<int>(std::ceil((b - a) / kPanel)));
  const double h = (b - a) / panels;
  // sin/cos of the nodes by angle addition: panel centres advance by h, nodes sit at fixed
  // offsets from them, so only 8 trigonometric calls per arc (this is the hot loop).
  const double ch = std::cos(h), sh = std::sin(h);
  double cm = std::cos(a + 0.5 * h), sm = std::sin(a + 0.5 * h);
  double co[4], so[4];
  for (int i = 0; i < 2; ++i) {
    co[i] = std::cos(0.5 * h * kGlNode[i]);
    so[i] = std::sin(0.5 * h * kGlNode[i]);
    co[3 - i] = co[i];
    so[3 - i] = -so[i];
  }
  double sum = 0.0;
  for (int k = 0; k < panels; ++k) {
    for (int i = 0; i < 4; ++i) {
      const double s = sm * co[i] + cm * so[i];
      const double c = cm * co[i] - sm * so[i];
      sum += kGlWeight[i] * std::sqrt(std::max(0.0, s * s * uu + c * c * vv + 2.0 * s * c * uv));
    }
    const double cn = cm * ch - sm * sh;
    sm = sm * ch + cm * sh;
    cm = cn;
  }
  return path.rho * 0.5 * h * sum;
}

double belt_application_parameter(const BeltPath& path, const Vec3& force) {
  // X'(psi).F = rho (sin psi F.u + cos psi F.v) = 0 -> the in-plane normal is along F there.
  const double fu = force.dot(path.u);
  const double fv = force.dot(path.v);
  double psi = std::atan2(-fv, fu);
  // Of the two roots (psi, psi + pi) take the one where the outward radial direction opposes F
  // (the belt pushes into the body).
  const Vec3 radial = -std::cos(psi) * path.u + std::sin(psi) * path.v;
  if (radial.dot(force) > 0.0) psi += kPi;
  // Bring it next to the arc interval and clamp into it.
  const double mid = 0.5 * (path.psi_p + path.psi_q);
  psi -= 2.0 * kPi * std::round((psi - mid) / (2.0 * kPi));
  return std::clamp(psi, path.psi_p, path.psi_q);
}

BeltPath wrap_belt(const BeltEllipsoid& e, const RestraintBodyMotion& body, const Vec3& p, const Vec3& q,
                   const Vec3& c) {
  BeltPath path = wrap_belt_toward(e, body, p, q, c - p);
  if (!path.wrapped) return path;
  // The belt lies on the body only where its straight line would cut into it. (A belt hanging
  // over a body with both ends beyond it, its line clear, is not represented: for torso belts
  // the anchor-buckle line always passes through the torso while the belt bears on it, and the
  // rule cannot be fooled by a body far away.)
  const Vec3 center = ellipsoid_center_world(e, body);
  const Vec3& a = e.semi_axes;
  auto image = [&](const Vec3& x) { return Vec3((body.rotation.transpose() * (x - center)).cwiseQuotient(a)); };
  const Vec3 ps = image(p), qs = image(q);
  const Vec3 d = qs - ps;
  const double t = std::clamp(-ps.dot(d) / d.squaredNorm(), 0.0, 1.0);
  if ((ps + t * d).norm() < 1.0) return path;
  return wrap_belt_toward(e, body, p, q, Vec3::Zero());  // straight
}

BeltPath wrap_belt_toward(const BeltEllipsoid& e, const RestraintBodyMotion& body, const Vec3& p, const Vec3& q,
                          const Vec3& side) {
  BeltPath out;
  const Vec3 pq = q - p;
  const double lpq = pq.norm();
  // Straight strand: the default when the plane misses the body or the line clears it.
  out.length = lpq;
  out.length_p = 0.5 * lpq;
  out.straight_p = lpq;
  out.dir_p = lpq > 0.0 ? Vec3(-pq / lpq) : Vec3::Zero();
  out.dir_q = -out.dir_p;
  out.lift_p = q;
  out.lift_q = p;
  out.application_point = 0.5 * (p + q);
  if (!(lpq > 0.0)) return out;

  // Affine image in which the ellipsoid is the unit sphere: x' = S^-1 R^T (x - c). Planes map to
  // planes and tangency is preserved, so the tangent construction can be done on a circle.
  const Mat3& r = body.rotation;
  const Vec3 center = ellipsoid_center_world(e, body);
  const Vec3& a = e.semi_axes;
  Vec3 ps = (r.transpose() * (p - center)).cwiseQuotient(a);
  Vec3 qs = (r.transpose() * (q - center)).cwiseQuotient(a);
  // An end inside the body (a buckle pressed into the pelvis, a guide on the surface) is taken
  // on the surface: the belt then leaves it tangentially and the path stays continuous as the end
  // crosses the surface (a radial lift-off would turn the belt direction abruptly).
  const double nps = ps.norm(), nqs = qs.norm();
  if (nps < 1.0 && nps > 0.0) ps /= nps;
  if (nqs < 1.0 && nqs > 0.0) qs /= nqs;
  const Vec3 sides = (r.transpose() * side).cwiseQuotient(a);
  const Vec3 ea = (qs - ps).normalized();
  Vec3 ev = sides - sides.dot(ea) * ea;
  const double evn = ev.norm();
  if (!(evn > 1e-12)) return out;
  ev /= evn;
  const Vec3 n = ea.cross(ev);
  const double h = n.dot(ps);
  if (std::abs(h) >= 1.0) return out;  // the plane misses the ellipsoid
  const double rho = std::sqrt(1.0 - h * h);
  const Vec3 m = h * n;

  // 2-D coordinates in the cut plane (u along PQ, v to the belt's side).
  const double up = (ps - m).dot(ea), vp = (ps - m).dot(ev);
  const double uq = (qs - m).dot(ea), vq = (qs - m).dot(ev);
  // psi runs over the top (+v) from the -u end (psi = 0) to the +u end (psi = pi).
  const double rp = std::hypot(up, vp), rq = std::hypot(uq, vq);
  const double gp = rp > rho ? std::acos(rho / rp) : 0.0;  // end inside the cut circle: no tangent
  const double gq = rq > rho ? std::acos(rho / rq) : 0.0;
  const double psi_p = std::atan2(vp, -up) + gp;
  const double psi_q = kPi - std::atan2(vq, uq) - gq;
  if (!(psi_q > psi_p)) return out;  // the straight line clears the body on this side

  out.wrapped = true;
  out.rho = rho;
  out.psi_p = psi_p;
  out.psi_q = psi_q;
  out.origin = center + r * m.cwiseProduct(a);
  out.u = r * ea.cwiseProduct(a);
  out.v = r * ev.cwiseProduct(a);
  out.lift_p = belt_arc_point(out, psi_p);
  out.lift_q = belt_arc_point(out, psi_q);
  out.dir_p = -belt_arc_tangent(out, psi_p).normalized();
  out.dir_q = belt_arc_tangent(out, psi_q).normalized();
  out.straight_p = (p - out.lift_p).norm();
  out.straight_q = (q - out.lift_q).norm();
  // Turning angle of the belt direction (-dir_p -> dir_q). An affine map keeps a turn below or
  // above a half turn on the same side of it, so the sphere-image arc decides the branch.
  const Vec3 t1 = -out.dir_p;
  const double turn = std::atan2(t1.cross(out.dir_q).norm(), t1.dot(out.dir_q));
  out.wrap_angle = (psi_q - psi_p) > kPi ? 2.0 * kPi - turn : turn;
  // Application point for equal tensions on both sides (the frictionless case).
  out.psi_application = belt_application_parameter(out, out.dir_p + out.dir_q);
  out.application_point = belt_arc_point(out, out.psi_application);
  out.normal = ellipsoid_normal(e, body, out.application_point);
  const double arc_p = belt_arc_length(out, psi_p, out.psi_application);
  const double arc_q = belt_arc_length(out, out.psi_application, psi_q);
  out.length_p = out.straight_p + arc_p;
  out.length = out.length_p + arc_q + out.straight_q;
  return out;
}

}  // namespace seatsim
