#pragma once
// Broad phase of the all-pairs contact evaluation: the surface x plane pairs that may penetrate,
// found without square roots, so that the exact depth (surface_plane) is computed only for them.
#include <cstddef>
#include <cstdint>

#include "contact/contact_forces.hpp"
#include "contact/contact_model.hpp"

namespace seatsim {

// Writes the candidate pairs to list[0 .. returned count) (room for every pair), grouped by plane (model order of
// the planes, ascending pair index within a plane). Conservative: every pair whose surface crosses
// its plane's (infinite) surface, penetration_depth > 0, is a candidate. Builds s.world_planes
// for the planes that pass the occupant box test. Planes not yet deployed at t are skipped unless
// `all_planes` (commit: a surface already past a bag's face when it deploys must be known).
std::size_t find_candidate_pairs(const ContactModel&, ContactState&, double t, const ContactInputs&, bool all_planes,
                                 std::uint32_t* list);

// Second, tighter test of one candidate against its world plane, with the support of the surface's
// bounding ellipsoid (axes2 = bounding_ellipsoid_axes2; exact for ellipsoids and spheres; no
// square root). True when the surface is surely wholly in front of the plane (penetration_depth
// <= 0) or, if `beyond_edges`, when it lies wholly beyond an edge of a bounded plane: farther
// from the rectangle along u or v than it reaches along that axis, so its deepest point projects
// outside the bounds and the pair cannot be in contact.
// The indices j < ns with row[j] < 0, ascending, written to near (room for ns); returns their
// count (the per-plane compaction of find_candidate_pairs; vectorised with AVX).
namespace contact_broad_phase {
std::size_t compact_candidates(const double* row, std::size_t ns, std::uint32_t* near);
}

bool surely_apart(const Plane& world, const RigidMotion& surface, const Vec3& axes2, bool beyond_edges);

}  // namespace seatsim
