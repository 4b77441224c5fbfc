// A reference for the Hertz impact that keeps what Hertz's closed form
// drops: the ball is a finite ball, not a half-space. Independent of the
// engine (its own mesh, element, solver and contact), used by test_hertz.
//
// Model: Hertz's own quasi-static impact (Johnson, Contact Mechanics, 1985,
// ch. 11, the elastic impact of spheres: the contact lasts long against the
// ball's wave transit, so the ball decelerates as a whole). At each instant the ball is in static
// equilibrium under the wall's contact pressure and its d'Alembert body
// force -rho a, uniform, whose total is the contact force F. Linear,
// small-strain elasticity; frictionless unilateral contact of the surface
// nodes with the rigid plane, on the initial shape (nodal gaps, the exact
// sphere). The approach delta(F) is the displacement of the ball's centre of
// mass toward the wall, and the peak force of an impact at speed v solves the
// energy balance 1/2 m v^2 = int_0^Fmax F d(delta) (Hertz's, with this
// delta in place of his). Hertz's F_max is this with the half-space
// approach delta_H = (3 F / (4 E* sqrt(R)))^(2/3) (Johnson, ch. 4).
//
// Discretization: axisymmetric 4-node quads with 2x2 Gauss points (full
// integration; the engine's quad4 is one-point with hourglass control) on a
// polar grid about the ball's centre, graded in angle toward the contact
// pole and in radius toward the surface; the cells at the centre are
// degenerate quads (their Gauss points stay off it). u_r = 0 on the axis,
// u_z = 0 at the pole (the pole is always in contact, so this fixes the
// translation and puts the wall at z = 0). The candidate surface nodes'
// flexibility comes from one unit-load solve each, and the contact problem
// at each load is a small linear complementarity problem, solved by
// projected Gauss-Seidel.
#pragma once

#include <vector>

namespace impact::test {

struct FiniteBallMesh {
  double pole_size = 2.5e-5;  // cell size at the contact pole (m)
  double growth = 1.04;       // cell-to-cell size ratio away from the pole
  double max_angle = 0.03;    // largest angular step (rad)
};

class FiniteBall {
 public:
  // radius R, Young's modulus, Poisson's ratio, density; candidate contact
  // nodes are the surface nodes within `reach` of the axis.
  FiniteBall(double radius, double young, double poisson, double density, FiniteBallMesh mesh,
             double reach);

  struct Point {
    double force;     // contact force F (N)
    double approach;  // centre-of-mass approach delta (m)
    double hertz_approach;
    int contact_nodes;
    double time;  // since the first touch, quasi-static (the peak's is t_c / 2)
  };
  // The loading curve at forces increasing by `ratio` from `first` up to
  // the peak of an impact at `speed` (work of F over delta = kinetic
  // energy), the last point being the peak (interpolated). The time comes
  // from the ball's speed, v^2 = v0^2 - 2 W(delta) / m, over each load step
  // with v^2 linear in delta there: dt = 2 d(delta) / (v_0 + v_1) (exact for
  // a linear v^2, which also takes the 1 / sqrt singularity at the peak).
  std::vector<Point> impact(double speed, double first = 1.0, double ratio = 1.01) const;

  double mass() const { return mass_; }
  int node_count() const { return static_cast<int>(x_.size()); }
  // Hertz's closed forms (REFERENCES.md) with this mesh's mass.
  double hertz_peak(double speed) const;
  double hertz_duration(double speed) const;

 private:
  double radius_, young_, poisson_, mass_ = 0;
  std::vector<double> x_, z_;
  std::vector<int> candidates_;      // node ids, from the pole outwards
  std::vector<double> flexibility_;  // u_z at candidate c from a unit load at d (c-major)
  std::vector<double> body_;         // u_z at candidate c from a unit total body force
  std::vector<double> com_contact_;  // centre-of-mass u_z from a unit load at d
  double com_body_ = 0;              // centre-of-mass u_z from a unit total body force
};

}  // namespace impact::test
