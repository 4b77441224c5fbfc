// The finite-ball reference of finite_ball.hpp.
#include "finite_ball.hpp"

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace impact::test {

namespace {

// Grid steps from 0 to `length` starting at `first` and growing by `growth`
// up to `largest`; the last step is cut at `length`.
std::vector<double> graded(double length, double first, double growth, double largest) {
  std::vector<double> s{0.0};
  double step = first;
  while (s.back() < length * (1 - 1e-12)) {
    s.push_back(std::min(length, s.back() + step));
    step = std::min(step * growth, largest);
  }
  return s;
}

}  // namespace

FiniteBall::FiniteBall(double radius, double young, double poisson, double density,
                       FiniteBallMesh mesh, double reach)
    : radius_(radius), young_(young), poisson_(poisson) {
  using std::numbers::pi;
  // Polar grid about the centre (0, R): angle from -pi/2 (the pole, on the
  // wall) to +pi/2, distance from R (the surface) down to 0 (the centre).
  const std::vector<double> angle_steps =
      graded(pi, mesh.pole_size / radius, mesh.growth, mesh.max_angle);
  const std::vector<double> depth =
      graded(radius, mesh.pole_size, mesh.growth, 2 * mesh.max_angle * radius);
  const int na = static_cast<int>(angle_steps.size()), nr = static_cast<int>(depth.size());
  std::vector<int> id(static_cast<std::size_t>(na * nr));
  for (int i = 0; i < nr; ++i) {
    for (int j = 0; j < na; ++j) {
      if (i == nr - 1 && j > 0) {  // the centre: one node
        id[i * na + j] = id[i * na];
        continue;
      }
      id[i * na + j] = static_cast<int>(x_.size());
      const double rho = radius - depth[i], theta = -pi / 2 + angle_steps[j];
      // The poles and the centre sit on the axis exactly.
      x_.push_back(j == 0 || j == na - 1 || i == nr - 1 ? 0.0 : rho * std::cos(theta));
      z_.push_back(radius + rho * std::sin(theta));
    }
  }
  const int nn = static_cast<int>(x_.size()), nd = 2 * nn;

  // Isotropic elasticity, axisymmetric strains (rr, zz, theta-theta, rz).
  const double lambda = young * poisson / ((1 + poisson) * (1 - 2 * poisson));
  const double mu = young / (2 * (1 + poisson));
  Eigen::Matrix4d d = Eigen::Matrix4d::Zero();
  d.topLeftCorner<3, 3>().setConstant(lambda);
  for (int k = 0; k < 3; ++k) d(k, k) = lambda + 2 * mu;
  d(3, 3) = mu;

  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::VectorXd body = Eigen::VectorXd::Zero(nd);  // consistent rho N dV on u_z
  const double g = 1 / std::sqrt(3.0);
  for (int i = 0; i + 1 < nr; ++i) {
    for (int j = 0; j + 1 < na; ++j) {
      // Counter-clockwise in (r, z): outward-in along the radius reverses
      // the (radius, angle) order.
      const int n[4] = {id[(i + 1) * na + j], id[i * na + j], id[i * na + j + 1],
                        id[(i + 1) * na + j + 1]};
      Eigen::Matrix<double, 8, 8> k = Eigen::Matrix<double, 8, 8>::Zero();
      for (double a : {-g, g}) {
        for (double b : {-g, g}) {
          const double shape[4] = {(1 - a) * (1 - b) / 4, (1 + a) * (1 - b) / 4,
                                   (1 + a) * (1 + b) / 4, (1 - a) * (1 + b) / 4};
          const double da[4] = {-(1 - b) / 4, (1 - b) / 4, (1 + b) / 4, -(1 + b) / 4};
          const double db[4] = {-(1 - a) / 4, -(1 + a) / 4, (1 + a) / 4, (1 - a) / 4};
          Eigen::Matrix2d jac = Eigen::Matrix2d::Zero();
          double r = 0;
          for (int c = 0; c < 4; ++c) {
            jac(0, 0) += da[c] * x_[n[c]];
            jac(0, 1) += da[c] * z_[n[c]];
            jac(1, 0) += db[c] * x_[n[c]];
            jac(1, 1) += db[c] * z_[n[c]];
            r += shape[c] * x_[n[c]];
          }
          const double det = jac.determinant();
          if (!(det > 0) || !(r > 0)) throw std::logic_error("FiniteBall: inverted cell");
          const Eigen::Matrix2d inv = jac.inverse();
          Eigen::Matrix<double, 4, 8> bm = Eigen::Matrix<double, 4, 8>::Zero();
          for (int c = 0; c < 4; ++c) {
            const double dr = inv(0, 0) * da[c] + inv(0, 1) * db[c];
            const double dz = inv(1, 0) * da[c] + inv(1, 1) * db[c];
            bm(0, 2 * c) = dr;
            bm(1, 2 * c + 1) = dz;
            bm(2, 2 * c) = shape[c] / r;
            bm(3, 2 * c) = dz;
            bm(3, 2 * c + 1) = dr;
          }
          const double w = 2 * pi * r * det;
          k += bm.transpose() * d * bm * w;
          for (int c = 0; c < 4; ++c) body(2 * n[c] + 1) += density * shape[c] * w;
          mass_ += density * w;
        }
      }
      for (int p = 0; p < 8; ++p)
        for (int q = 0; q < 8; ++q)
          triplets.emplace_back(2 * n[p / 2] + p % 2, 2 * n[q / 2] + q % 2, k(p, q));
    }
  }

  // Supports: u_r = 0 on the axis, u_z = 0 at the pole (node 0).
  std::vector<int> free(static_cast<std::size_t>(nd), -1);
  int nf = 0;
  for (int dof = 0; dof < nd; ++dof) {
    const bool fixed = (dof % 2 == 0 && x_[dof / 2] == 0.0) || dof == 1;
    if (!fixed) free[dof] = nf++;
  }
  std::vector<Eigen::Triplet<double>> kept;
  for (const auto& t : triplets)
    if (free[t.row()] >= 0 && free[t.col()] >= 0)
      kept.emplace_back(free[t.row()], free[t.col()], t.value());
  Eigen::SparseMatrix<double> stiffness(nf, nf);
  stiffness.setFromTriplets(kept.begin(), kept.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(stiffness);
  if (solver.info() != Eigen::Success) throw std::logic_error("FiniteBall: singular stiffness");
  auto solve = [&](const Eigen::VectorXd& load) {
    Eigen::VectorXd reduced(nf);
    for (int dof = 0; dof < nd; ++dof)
      if (free[dof] >= 0) reduced(free[dof]) = load(dof);
    const Eigen::VectorXd u = solver.solve(reduced);
    Eigen::VectorXd full = Eigen::VectorXd::Zero(nd);
    for (int dof = 0; dof < nd; ++dof)
      if (free[dof] >= 0) full(dof) = u(free[dof]);
    return full;
  };
  // Centre-of-mass u_z: the consistent mass weights (body) over the mass.
  auto com = [&](const Eigen::VectorXd& u) { return body.dot(u) / mass_; };

  // Surface nodes (i = 0) from the pole outward, within reach of the axis.
  for (int j = 1; j < na && x_[id[j]] < reach; ++j) candidates_.push_back(id[j]);
  const int nc = static_cast<int>(candidates_.size());
  const Eigen::VectorXd ub = solve(-body / mass_);  // body force of total -1 N
  com_body_ = com(ub);
  flexibility_.resize(static_cast<std::size_t>(nc * nc));
  body_.resize(nc);
  com_contact_.resize(nc);
  for (int c = 0; c < nc; ++c) {
    body_[c] = ub(2 * candidates_[c] + 1);
    Eigen::VectorXd load = Eigen::VectorXd::Zero(nd);
    load(2 * candidates_[c] + 1) = 1;
    const Eigen::VectorXd u = solve(load);
    com_contact_[c] = com(u);
    for (int e = 0; e < nc; ++e) flexibility_[e * nc + c] = u(2 * candidates_[e] + 1);
  }
}

double FiniteBall::hertz_peak(double speed) const {
  // REFERENCES.md (Chung & Ooi 2011) with m* = m, R* = R, E* = E / (1 - nu^2).
  const double es = young_ / (1 - poisson_ * poisson_);
  const double dmax = std::pow(15 * mass_ * speed * speed / (16 * es * std::sqrt(radius_)), 0.4);
  return 4.0 / 3.0 * es * std::sqrt(radius_) * std::pow(dmax, 1.5);
}

double FiniteBall::hertz_duration(double speed) const {
  const double es = young_ / (1 - poisson_ * poisson_);
  return 2.868 * std::pow(mass_ * mass_ / (radius_ * es * es * speed), 0.2);
}

std::vector<FiniteBall::Point> FiniteBall::impact(double speed, double first, double ratio) const {
  const int nc = static_cast<int>(candidates_.size());
  const double es = young_ / (1 - poisson_ * poisson_);
  const double kinetic = 0.5 * mass_ * speed * speed;
  std::vector<Point> curve;
  std::vector<double> reaction(nc, 0.0);  // warm start from the last load
  double work = 0;
  for (double force = first;; force *= ratio) {
    // Gap of candidate c: z_c + F u_z(body) + sum_d W_cd R_d >= 0, R >= 0,
    // complementary (the pole takes the rest of F).
    for (int sweep = 0;; ++sweep) {
      double change = 0;
      for (int c = 0; c < nc; ++c) {
        double gap = z_[candidates_[c]] + force * body_[c];
        for (int e = 0; e < nc; ++e) gap += flexibility_[c * nc + e] * reaction[e];
        const double next = std::max(0.0, reaction[c] - gap / flexibility_[c * nc + c]);
        change = std::max(change, std::abs(next - reaction[c]));
        reaction[c] = next;
      }
      if (change < 1e-13 * force) break;
      if (sweep == 100000) throw std::runtime_error("FiniteBall: contact problem did not converge");
    }
    if (reaction[nc - 1] > 0)
      throw std::runtime_error("FiniteBall: contact reaches the last candidate");
    double approach = -force * com_body_;
    int contacts = 1;  // the pole
    for (int c = 0; c < nc; ++c) {
      approach -= com_contact_[c] * reaction[c];
      contacts += reaction[c] > 0;
    }
    Point p{force, approach, std::pow(3 * force / (4 * es * std::sqrt(radius_)), 2.0 / 3.0),
            contacts, 0};
    const Point last = curve.empty() ? Point{0, 0, 0, 1, 0} : curve.back();
    const double step = 0.5 * (p.force + last.force) * (p.approach - last.approach);
    auto speed_at = [&](double w) {
      return std::sqrt(std::max(0.0, speed * speed - 2 * w / mass_));
    };
    const double v0 = speed_at(work);
    if (work + step >= kinetic) {
      // The peak within this load step, linear in the work.
      const double s = (kinetic - work) / step;
      p = {last.force + s * (p.force - last.force),
           last.approach + s * (p.approach - last.approach),
           last.hertz_approach + s * (p.hertz_approach - last.hertz_approach), p.contact_nodes, 0};
      p.time = last.time + 2 * (p.approach - last.approach) / v0;
      curve.push_back(p);
      return curve;
    }
    work += step;
    p.time = last.time + 2 * (p.approach - last.approach) / (v0 + speed_at(work));
    curve.push_back(p);
  }
}

}  // namespace impact::test
