// Segment-to-segment (mortar) transfer weights for node-to-surface contact
// between bodies. Node-to-surface contact ties a slave node to the master
// shape functions at its closest point, N_j(x_s), and fails the contact patch
// test on non-matching meshes (Taylor & Papadopoulos 1991): a uniform pressure
// reaches the master nodes as forces that are not p A_j. The mortar transfer
// ties it to the master surface over its whole support instead:
//   kappa_sj = int psi_s N_j dA / int psi_s dA,
// the integral over the slave facets around the node, N_j evaluated at the
// projection of each point onto the master surface (along the slave facet's
// normal), psi_s the dual (biorthogonal) slave basis of Wohlmuth (2000):
//   psi_i = sum_k A_ik phi_k per facet, A = D M^-1,
//   M_ik = int phi_i phi_k dA, D = diag(int phi_i dA),
// so that int psi_i phi_k = delta_ik int phi_i (on a triangle psi_i =
// 3 lambda_i - 1; on a segment psi_1 = 2 phi_1 - phi_2). Why this passes the
// patch test: with slave impulses r_s = p int phi_s (a uniform pressure on
// the slave side) the master node j receives
//   sum_s kappa_sj r_s = p int (sum_s psi_s) N_j = p int N_j,
// since the psi_s sum to one; that is the master's share of the uniform
// pressure, whatever the meshes. Why the dual basis rather than phi: where
// the meshes match, int psi_s N_j = delta_sj int phi_s and the weights are
// the node-to-node ones (kappa = 1 on the facing node), so matching meshes
// keep their exact node-on-node contact. (Puso & Laursen 2004 and Popp et al.
// 2010 integrate the same segment-based way: clip each master facet's
// projection against the slave facet, triangulate, integrate.)
//
// Here: the integrals of one slave facet against the master facets that face
// it. Plain inputs, like contact_geometry.hpp.
#pragma once

#include <array>
#include <span>

#include "model/model.hpp"

namespace impact {

struct MortarMaster {
  std::array<Vec3, 4> x{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};  // corners (2 for a segment, 3 or 4 in 3D)
  std::array<int, 4> node{-1, -1, -1, -1};  // their node ids
  int corners = 0;
};

struct MortarFacet {
  static constexpr int kMaxNodes = 32;
  int corners = 0;
  double area = 0;     // the slave facet's area (its projection on its plane)
  double covered = 0;  // the part of it that facing master facets cover
  int count = 0;       // master nodes with a weight
  bool overflow = false;  // more than kMaxNodes master nodes: the integrals are incomplete
  std::array<int, kMaxNodes> node{};
  std::array<std::array<double, kMaxNodes>, 4> integral{};  // [slave corner][master node]: int psi_i N_j
  // True when the facing master facets cover the whole slave facet (to a
  // relative 1e-6): only then do the integrals hold its whole support.
  bool complete() const { return !overflow && area > 0 && covered >= (1 - 1e-6) * area; }
};

// The integrals int psi_i N_j dA over one slave facet (corners in the
// orientation of contact_geometry.hpp: 2 in the x-y plane, 3 or 4 in 3D)
// against the master facets that face it (outward normals opposed by more
// than 60 degrees); other master facets are skipped. radial: the axisymmetric
// measure r dA, r = x (2D only).
void integrate_mortar_facet(std::span<const Vec3> slave, std::span<const MortarMaster> masters,
                            bool radial, MortarFacet& out);

}  // namespace impact
