// Internal: the recursive Newton-Euler inverse dynamics templated on the scalar, over the same
// chain data as KDL's ChainIdSolver_RNE (dynamics.cpp builds both from Robot::segments() and the
// payload). One implementation gives doubles (inverse_dynamics_values below is the same recursion
// specialised for them: the planner's samples), Dual<double, K> (exact
// dtau/dq and dtau/dq'), Interval (an enclosure of tau over a box of states) and
// Dual<Interval, 1> (an enclosure of dtau/dt for the mean-value form).
//
// Conventions (KDL's): segment i's frame is origin_i * motion_i(q_i) of its parent's; twists and
// wrenches are expressed in the segment's own frame, (linear, angular); the base accelerates
// at -gravity (which gives the gravity torques); a body is mass m, first moment h = m c and
// rotational inertia I_o about the frame origin.
#pragma once

#include "timejerk/dynamics/interval.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <vector>

namespace timejerk::rne {

struct Link {
  bool movable = true;
  bool prismatic = false;
  Eigen::Matrix3d R;   // origin rotation (parent <- joint frame)
  Eigen::Vector3d p;   // origin translation [m]
  Eigen::Vector3d a;   // unit joint axis in the joint frame
  double m = 0.0;      // [kg]
  Eigen::Vector3d h;   // m c [kg m]
  Eigen::Matrix3d I;   // about the frame origin [kg m^2]
  // R [a]x and R a a^T: the origin rotation times Rodrigues' terms, so that
  // R Rot(a, q) = c R + s RK + (1 - c) RA (inverse_dynamics_values; set by prepare_link)
  Eigen::Matrix3d RK = Eigen::Matrix3d::Zero(), RA = Eigen::Matrix3d::Zero();
};

/// Fills the link's precomputed rotation terms from R and a.
inline void prepare_link(Link& k) {
  Eigen::Matrix3d K;
  K << 0.0, -k.a[2], k.a[1], k.a[2], 0.0, -k.a[0], -k.a[1], k.a[0], 0.0;
  k.RK = k.R * K;
  k.RA = k.R * (k.a * k.a.transpose());
}

struct Chain {
  std::vector<Link> links;
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);
  Eigen::VectorXd viscous, coulomb;  // (n,) or empty
  int dof = 0;
};

template <typename T>
using V3 = std::array<T, 3>;

template <typename T>
V3<T> add(const V3<T>& x, const V3<T>& y) {
  return {x[0] + y[0], x[1] + y[1], x[2] + y[2]};
}
template <typename T>
V3<T> sub(const V3<T>& x, const V3<T>& y) {
  return {x[0] - y[0], x[1] - y[1], x[2] - y[2]};
}
template <typename T>
V3<T> cross(const V3<T>& x, const V3<T>& y) {
  return {x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]};
}
template <typename T>
V3<T> cross(const Eigen::Vector3d& x, const V3<T>& y) {
  return {x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]};
}
template <typename T>
T dot(const Eigen::Vector3d& x, const V3<T>& y) {
  return x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
}
template <typename T>
V3<T> scale(const T& s, const Eigen::Vector3d& x) {
  return {s * x[0], s * x[1], s * x[2]};
}
template <typename T>
V3<T> scale(const T& s, const V3<T>& x) {
  return {s * x[0], s * x[1], s * x[2]};
}
template <typename T>
V3<T> mul(const Eigen::Matrix3d& M, const V3<T>& x) {
  return {M(0, 0) * x[0] + M(0, 1) * x[1] + M(0, 2) * x[2],
          M(1, 0) * x[0] + M(1, 1) * x[1] + M(1, 2) * x[2],
          M(2, 0) * x[0] + M(2, 1) * x[1] + M(2, 2) * x[2]};
}
template <typename T>
V3<T> mul_transposed(const Eigen::Matrix3d& M, const V3<T>& x) {
  return {M(0, 0) * x[0] + M(1, 0) * x[1] + M(2, 0) * x[2],
          M(0, 1) * x[0] + M(1, 1) * x[1] + M(2, 1) * x[2],
          M(0, 2) * x[0] + M(1, 2) * x[1] + M(2, 2) * x[2]};
}

// Rot(a, theta)^T y = Rot(a, -theta) y (Rodrigues) and Rot(a, theta) y, from c = cos, s = sin.
template <typename T>
V3<T> rotate(const Eigen::Vector3d& a, const T& c, const T& s, const V3<T>& y, double sense) {
  const T ay = dot(a, y);
  const V3<T> axy = cross(a, y);
  const T one_minus_c = T(1.0) - c;
  const T ss = sense * s;
  V3<T> out;
  for (int i = 0; i < 3; ++i) out[i] = c * y[i] + ss * axy[i] + (one_minus_c * ay) * a[i];
  return out;
}

/// Chains up to this many segments keep the recursion's state on the stack (a thread_local
/// buffer in a shared library costs a TLS lookup per call); longer ones allocate.
inline constexpr std::size_t kStackLinks = 24;

/// tau (dof,) = ID(q, qd, qdd) with the chain's friction (the Coulomb step only when `coulomb`);
/// T any scalar of interval.hpp or double.
template <typename T>
void inverse_dynamics(const Chain& chain, const T* q, const T* qd, const T* qdd, T* tau,
                      bool coulomb = true) {
  using std::cos;
  using std::sin;
  const std::size_t L = chain.links.size();
  // per link: {force, torque} of its body, and {cos, sin} of its joint
  std::array<std::array<V3<T>, 2>, kStackLinks> w_stack;
  std::array<std::array<T, 2>, kStackLinks> cs_stack;
  std::vector<std::array<V3<T>, 2>> w_heap;
  std::vector<std::array<T, 2>> cs_heap;
  if (L > kStackLinks) w_heap.resize(L), cs_heap.resize(L);
  std::array<V3<T>, 2>* w = L > kStackLinks ? w_heap.data() : w_stack.data();
  std::array<T, 2>* cs = L > kStackLinks ? cs_heap.data() : cs_stack.data();
  V3<T> v{T(0.0), T(0.0), T(0.0)}, om = v;
  V3<T> acc{T(-chain.gravity[0]), T(-chain.gravity[1]), T(-chain.gravity[2])},
      alpha{T(0.0), T(0.0), T(0.0)};
  int j = 0;
  for (std::size_t i = 0; i < L; ++i) {
    const Link& k = chain.links[i];
    T qi(0.0), qdi(0.0), qddi(0.0);
    if (k.movable) qi = q[j], qdi = qd[j], qddi = qdd[j], ++j;
    // Into this frame: x_c = Rot^T R^T (x_p) for a revolute joint, with v_p - p x omega_p.
    const auto in = [&](const V3<T>& x) -> V3<T> {
      const V3<T> y = mul_transposed(k.R, x);
      if (!k.movable || k.prismatic) return y;
      return rotate(k.a, cs[i][0], cs[i][1], y, -1.0);
    };
    if (k.movable && !k.prismatic) cs[i] = {cos(qi), sin(qi)};
    V3<T> v_p = sub(v, cross(k.p, om)), a_p = sub(acc, cross(k.p, alpha));
    if (k.movable && k.prismatic) {
      // origin then translation by a q: p_total = p + R a q; moving the reference point
      const V3<T> shift = scale(qi, k.a);  // in the joint frame
      v_p = in(v_p), a_p = in(a_p);
      om = in(om), alpha = in(alpha);
      v_p = sub(v_p, cross(shift, om)), a_p = sub(a_p, cross(shift, alpha));
    } else {
      v_p = in(v_p), a_p = in(a_p);
      om = in(om), alpha = in(alpha);
    }
    v = v_p, acc = a_p;
    if (k.movable) {
      // joint twist S qd: (a qd, 0) prismatic, (0, a qd) revolute; a += S qdd + (v, om) x S qd
      const V3<T> sqd = scale(qdi, k.a), sqdd = scale(qddi, k.a);
      if (k.prismatic) {
        v = add(v, sqd);
        acc = add(add(acc, sqdd), cross(om, sqd));
      } else {
        om = add(om, sqd);
        alpha = add(add(alpha, sqdd), cross(om, sqd));
        acc = add(acc, cross(v, sqd));
      }
    }
    // f = I a + v x* (I v): I t = (m v - h x om, I_o om + h x v)
    const V3<T> iv_f = sub(scale(T(k.m), v), cross(k.h, om));
    const V3<T> iv_n = add(mul(k.I, om), cross(k.h, v));
    const V3<T> ia_f = sub(scale(T(k.m), acc), cross(k.h, alpha));
    const V3<T> ia_n = add(mul(k.I, alpha), cross(k.h, acc));
    w[i][0] = add(ia_f, cross(om, iv_f));
    w[i][1] = add(add(ia_n, cross(om, iv_n)), cross(v, iv_f));
  }
  // Backward: tau_j = S . f; the parent gains X f (force R f, torque R n + p_total x R f).
  for (std::size_t r = L; r-- > 0;) {
    const Link& k = chain.links[r];
    V3<T>& f = w[r][0];
    V3<T>& n = w[r][1];
    if (k.movable) {
      --j;
      tau[j] = k.prismatic ? dot(k.a, f) : dot(k.a, n);
    }
    if (r == 0) break;
    V3<T> fo = f, no = n;
    if (k.movable && !k.prismatic) {
      fo = rotate(k.a, cs[r][0], cs[r][1], fo, 1.0);
      no = rotate(k.a, cs[r][0], cs[r][1], no, 1.0);
    } else if (k.movable) {
      no = add(no, cross(scale(q[j], k.a), fo));  // the translation in the joint frame
    }
    fo = mul(k.R, fo);
    no = add(mul(k.R, no), cross(k.p, fo));
    w[r - 1][0] = add(w[r - 1][0], fo);
    w[r - 1][1] = add(w[r - 1][1], no);
  }
  for (int i = 0; i < chain.dof; ++i) {
    if (chain.viscous.size()) tau[i] = tau[i] + chain.viscous[i] * qd[i];
    if (coulomb && chain.coulomb.size()) tau[i] = tau[i] + chain.coulomb[i] * sign(qd[i]);
  }
}

/// inverse_dynamics on doubles, the same recursion specialised for values: each joint's frame
/// change is one 3x3 matrix E = R Rot(a, q) (from the link's precomputed RK, RA) applied to the
/// four propagated vectors and, on the way back, to the body's wrench, where the generic
/// template applies R and Rodrigues' formula to each vector. Equal to inverse_dynamics<double>
/// (and KDL's) to rounding; 2x fewer operations per link.
inline void inverse_dynamics_values(const Chain& chain, const double* q, const double* qd,
                                    const double* qdd, double* tau, bool coulomb = true) {
  using Vec = Eigen::Vector3d;
  using Mat = Eigen::Matrix3d;
  const std::size_t L = chain.links.size();
  std::array<Mat, kStackLinks> e_stack;
  std::array<std::array<Vec, 2>, kStackLinks> w_stack;
  std::vector<Mat> e_heap;
  std::vector<std::array<Vec, 2>> w_heap;
  if (L > kStackLinks) e_heap.resize(L), w_heap.resize(L);
  Mat* E = L > kStackLinks ? e_heap.data() : e_stack.data();
  std::array<Vec, 2>* w = L > kStackLinks ? w_heap.data() : w_stack.data();
  Vec v = Vec::Zero(), om = Vec::Zero(), acc = -chain.gravity, alpha = Vec::Zero();
  int j = 0;
  for (std::size_t i = 0; i < L; ++i) {
    const Link& k = chain.links[i];
    double qi = 0.0, qdi = 0.0, qddi = 0.0;
    if (k.movable) qi = q[j], qdi = qd[j], qddi = qdd[j], ++j;
    if (k.movable && !k.prismatic) {
      const double c = std::cos(qi), s = std::sin(qi);
      E[i] = c * k.R + s * k.RK + (1.0 - c) * k.RA;
    } else {
      E[i] = k.R;
    }
    const Mat& Et = E[i];
    Vec v_p = Et.transpose() * (v - k.p.cross(om));
    Vec a_p = Et.transpose() * (acc - k.p.cross(alpha));
    om = Et.transpose() * om;
    alpha = Et.transpose() * alpha;
    if (k.movable && k.prismatic) {
      const Vec shift = qi * k.a;
      v_p -= shift.cross(om);
      a_p -= shift.cross(alpha);
    }
    v = v_p, acc = a_p;
    if (k.movable) {
      const Vec sqd = qdi * k.a, sqdd = qddi * k.a;
      if (k.prismatic) {
        v += sqd;
        acc += sqdd + om.cross(sqd);
      } else {
        om += sqd;
        alpha += sqdd + om.cross(sqd);
        acc += v.cross(sqd);
      }
    }
    const Vec iv_f = k.m * v - k.h.cross(om);
    const Vec iv_n = k.I * om + k.h.cross(v);
    const Vec ia_f = k.m * acc - k.h.cross(alpha);
    const Vec ia_n = k.I * alpha + k.h.cross(acc);
    w[i][0] = ia_f + om.cross(iv_f);
    w[i][1] = ia_n + om.cross(iv_n) + v.cross(iv_f);
  }
  for (std::size_t r = L; r-- > 0;) {
    const Link& k = chain.links[r];
    const Vec& f = w[r][0];
    const Vec& n = w[r][1];
    if (k.movable) {
      --j;
      tau[j] = k.prismatic ? k.a.dot(f) : k.a.dot(n);
    }
    if (r == 0) break;
    const Vec fo = E[r] * f;
    Vec no = (k.movable && k.prismatic) ? Vec(E[r] * (n + (q[j] * k.a).cross(f))) : Vec(E[r] * n);
    no += k.p.cross(fo);
    w[r - 1][0] += fo;
    w[r - 1][1] += no;
  }
  for (int i = 0; i < chain.dof; ++i) {
    if (chain.viscous.size()) tau[i] += chain.viscous[i] * qd[i];
    if (coulomb && chain.coulomb.size()) tau[i] += chain.coulomb[i] * sign(qd[i]);
  }
}

}  // namespace timejerk::rne
