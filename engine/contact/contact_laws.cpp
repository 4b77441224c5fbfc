#include "contact/contact_laws.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace impact {

// DESIGN.md "Contact": projection of x = (x_n, x_t), s = |x_t|:
// mu s <= -x_n -> 0;  s <= mu x_n -> x;  else r_n = (x_n + mu s)/(1 + mu^2),
// r_t = mu r_n x_t / s.
Vec3 project_on_cone(const Vec3& x, const Vec3& n, double mu) {
  const double xn = x.dot(n);
  const Vec3 xt = x - xn * n;
  const double st = xt.norm();
  if (mu * st <= -xn) return Vec3::Zero();
  if (st <= mu * xn) return x;
  if (xn <= 0 && mu == 0) return Vec3::Zero();
  const double rn = (xn + mu * st) / (1 + mu * mu);
  return rn * n + (st > 0 ? mu * rn / st : 0.0) * xt;
}

// DESIGN.md "Contact", isolated contact with isotropic W = 1 / mass:
// r_n = max(0, -q_n / W), r_t = -q_t / W scaled back onto |r_t| <= mu r_n.
Vec3 radial_return(const Vec3& q, const Vec3& n, double mass, double mu) {
  const double qn = q.dot(n);
  if (qn >= 0) return Vec3::Zero();
  const double rn = -mass * qn;
  Vec3 rt = -mass * (q - qn * n);
  const double st = rt.norm();
  if (st > mu * rn) rt *= (st > 0 ? mu * rn / st : 0.0);
  return rn * n + rt;
}

// DESIGN.md "Contact", orthotropic friction: the radial return in the scaled
// metric T = diag(1, 1/mu1, 1/mu2), i.e. onto (r_t1 / mu1)^2 + (r_t2 / mu2)^2
// <= r_n^2 along the trial -mass q_t.
Vec3 radial_return_orthotropic(const Vec3& q, const Vec3& n, double mass, double mu1, double mu2,
                               const Vec3& friction_direction) {
  const double qn = q.dot(n);
  if (qn >= 0) return Vec3::Zero();
  const double rn = -mass * qn;
  Vec3 rt = -mass * (q - qn * n);
  Vec3 t1 = friction_direction - friction_direction.dot(n) * n;
  if (t1.squaredNorm() < 1e-24) t1 = n.unitOrthogonal();  // direction along n: any tangent
  t1.normalize();
  const Vec3 t2 = n.cross(t1);
  const double a = rt.dot(t1), b = rt.dot(t2);
  // Scaled size of the trial (a zero coefficient holds nothing in its direction).
  const double sa = mu1 > 0 ? a / mu1 : (a != 0 ? INFINITY : 0.0);
  const double sb = mu2 > 0 ? b / mu2 : (b != 0 ? INFINITY : 0.0);
  const double scaled = std::sqrt(sa * sa + sb * sb);
  if (scaled > rn) {
    if (std::isinf(scaled)) {
      // One coefficient zero: slide freely along it, the other limited alone.
      const double ka = mu1 > 0 ? std::min(1.0, mu1 * rn / std::max(std::abs(a), 1e-300)) : 0.0;
      const double kb = mu2 > 0 ? std::min(1.0, mu2 * rn / std::max(std::abs(b), 1e-300)) : 0.0;
      rt = ka * a * t1 + kb * b * t2;
    } else {
      rt *= rn / scaled;
    }
  }
  return rn * n + rt;
}

// De Saxce & Feng (1991): r <- proj_K(r - rho (u + mu |u_t| n)),
// u = q + W r; rho adapted as DESIGN.md "Contact" says (shrink by 2/3 while
// rho |du| > 0.9 |dr|, grow by 3/2 when rho |du| < 0.3 |dr| and the change
// fell).
BipotentialResult bipotential_iteration(const Vec3& q, const Vec3& n, const Mat3& W, double mu,
                                        const Vec3& r0, const BipotentialOptions& options) {
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(W, Eigen::EigenvaluesOnly);
  const double lmax = eig.eigenvalues()(2), lmin = std::max(eig.eigenvalues()(0), 1e-300);
  BipotentialResult out;
  Vec3 r = r0;
  double rho = options.rho > 0 ? options.rho : 1.0 / lmax;
  const double scale = q.norm() / lmin;
  double last = INFINITY;
  for (int it = 0; it < options.max_iterations; ++it) {
    const Vec3 u = q + W * r;
    const Vec3 ut = u - u.dot(n) * n;
    const Vec3 next = project_on_cone(r - rho * (u + mu * ut.norm() * n), n, mu);
    const Vec3 dr = next - r;
    const double change = dr.norm();
    r = next;
    if (change <= options.tolerance * scale) {
      out.r = r;
      out.iterations = it + 1;
      out.converged = true;
      out.rho = rho;
      return out;
    }
    if (options.adapt_rho) {
      const double du = (W * dr).norm();
      if (rho * du > 0.9 * change)
        rho *= 2.0 / 3.0;
      else if (rho * du < 0.3 * change && change < last)
        rho *= 1.5;
    }
    last = change;
  }
  out.r = r;
  out.iterations = options.max_iterations;
  out.rho = rho;
  return out;
}

bool bipotential_cases(const Vec3& q, const Vec3& n, const Mat3& W, double mu, Vec3& r) {
  const double qn = q.dot(n);
  if (qn >= 0) {
    r = Vec3::Zero();
    return true;
  }
  const Eigen::LDLT<Mat3> ldlt(W);
  const Vec3 stick = -ldlt.solve(q);
  const double sn = stick.dot(n);
  const Vec3 st = stick - sn * n;
  if (sn >= 0 && st.norm() <= mu * sn) {
    r = stick;
    return true;
  }
  if (mu == 0) {
    const double d = n.dot(W * n);
    if (!(d > 0)) return false;
    r = (-qn / d) * n;
    return true;
  }
  // The angle from the stick trial's tangential direction (or any tangent).
  const Vec3 e1 = st.squaredNorm() > 0 ? Vec3(st.normalized()) : Vec3(n.unitOrthogonal());
  const Vec3 e2 = n.cross(e1);
  struct Eval {
    bool ok;
    double rn, f, g;
  };
  auto eval = [&](double th) {
    const Vec3 t = std::cos(th) * e1 + std::sin(th) * e2;
    const Vec3 a = W * (n + mu * t);
    const double na = n.dot(a);
    if (!(na > 0)) return Eval{false, 0, 0, 0};
    const double rn = -qn / na;
    const Vec3 u = q + rn * a;
    const Vec3 ut = u - u.dot(n) * n;
    return Eval{true, rn, ut.dot(n.cross(t)), ut.dot(t)};
  };
  // Brackets [a, b] of f's sign changes where u_t opposes t, nearest the
  // trial direction first: steps of pi / 16 out to either side.
  constexpr int kSteps = 16;
  constexpr double kStep = 3.14159265358979323846 / kSteps;
  const Eval e0 = eval(0);
  Eval prev_lo = e0, prev_hi = e0;
  for (int k = 1; k <= kSteps; ++k) {
    for (int side : {1, -1}) {
      const double th1 = side * k * kStep, th0 = side * (k - 1) * kStep;
      Eval& prev = side > 0 ? prev_hi : prev_lo;
      const Eval e1v = eval(th1);
      const bool bracket = prev.ok && e1v.ok && (prev.f <= 0) != (e1v.f <= 0) &&
                           (prev.g < 0 || e1v.g < 0);
      if (bracket) {
        // Illinois (regula falsi whose kept end's value is halved when it
        // is kept twice): superlinear, and [a, b] always brackets the root.
        double a = th0, b = th1, fa = prev.f, fb = e1v.f;
        int side = 0;
        for (int it = 0; it < 100 && std::abs(b - a) > 1e-15 && fa != fb; ++it) {
          const double c = (a * fb - b * fa) / (fb - fa);
          const Eval ec = eval(c);
          if (!ec.ok) break;
          if (ec.f == 0) {
            a = b = c;
            fa = fb = 0;
            break;
          }
          if ((ec.f < 0) == (fb < 0)) {
            b = c;
            fb = ec.f;
            if (side == -1) fa *= 0.5;
            side = -1;
          } else {
            a = c;
            fa = ec.f;
            if (side == 1) fb *= 0.5;
            side = 1;
          }
        }
        const double th = std::abs(fb) <= std::abs(fa) ? b : a;
        const Eval e = eval(th);
        if (e.ok && e.g < 0 && e.rn >= 0) {
          const Vec3 t = std::cos(th) * e1 + std::sin(th) * e2;
          r = e.rn * (n + mu * t);
          return true;
        }
      }
      prev = e1v;
    }
  }
  return false;
}

Mat3 cross_matrix(const Vec3& a) {
  Mat3 X;
  X << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return X;
}

// W_body = C^2 / M 1 - [R]x I^-1 [R]x (the velocity change of the contact
// point: dV = C p / M, d omega = I^-1 (R x p), du = C dV + d omega x R).
// Added in one expression (Eigen evaluates it as W += C^2/M 1, then
// W -= the product): the order the solve's W has always been summed in.
void add_rigid_body_flexibility(Mat3& W, double C, const Vec3& R, double mass,
                                const Mat3& inv_inertia) {
  const Mat3 X = cross_matrix(R);
  W += (C * C / mass) * Mat3::Identity() - X * inv_inertia * X;
}

}  // namespace impact
