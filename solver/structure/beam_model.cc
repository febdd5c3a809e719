#include "solver/structure/beam_model.h"

#include <algorithm>

namespace aeroel::structure {

int BeamModel::add_element(int node1, int node2, const BeamSection& section) {
  elements.push_back(make_element(node1, node2, nodes[node1], nodes[node2], section));
  return static_cast<int>(elements.size()) - 1;
}

BeamState rest_state(const BeamModel& model) {
  BeamState s;
  s.p = Eigen::VectorXd::Zero(model.dofs());
  s.v = Eigen::VectorXd::Zero(model.dofs());
  s.a = Eigen::VectorXd::Zero(model.dofs());
  return s;
}

Eigen::VectorXd lumped_mass(const BeamModel& model) {
  Eigen::VectorXd m = Eigen::VectorXd::Zero(model.dofs());
  for (const BeamElement& el : model.elements) {
    const double half_mass = 0.5 * el.section.rhoA * el.l0;
    const double half_inertia = 0.5 * el.section.rhoI * el.l0;
    for (int node : {el.node1, el.node2}) {
      m[3 * node] += half_mass;
      m[3 * node + 1] += half_mass;
      m[3 * node + 2] += half_inertia;
    }
  }
  for (const PointMass& pm : model.point_masses) {
    m[3 * pm.node] += pm.mass;
    m[3 * pm.node + 1] += pm.mass;
    m[3 * pm.node + 2] += pm.inertia;
  }
  return m;
}

Eigen::VectorXd free_dofs(const BeamModel& model) {
  Eigen::VectorXd mask = Eigen::VectorXd::Ones(model.dofs());
  for (const Support& s : model.supports) {
    if (s.u) mask[3 * s.node] = 0.0;
    if (s.v) mask[3 * s.node + 1] = 0.0;
    if (s.theta) mask[3 * s.node + 2] = 0.0;
  }
  return mask;
}

Vec6 element_dofs(const BeamElement& el, const Eigen::VectorXd& p) {
  Vec6 pe;
  pe << p.segment<3>(3 * el.node1), p.segment<3>(3 * el.node2);
  return pe;
}

namespace {

void scatter(const BeamElement& el, const Vec6& fe, const Mat6* Ke, Eigen::VectorXd& f,
             Eigen::MatrixXd* K) {
  const int base[2] = {3 * el.node1, 3 * el.node2};
  for (int a = 0; a < 2; ++a) {
    f.segment<3>(base[a]) += fe.segment<3>(3 * a);
    if (K) {
      for (int b = 0; b < 2; ++b) K->block<3, 3>(base[a], base[b]) += Ke->block<3, 3>(3 * a, 3 * b);
    }
  }
}

// Springs to ground are linear, so their midpoint force k (p_t + p_next)/2 is exactly
// energy-conserving and their tangent in p_next is k/2.
void add_springs(const BeamModel& model, const Eigen::VectorXd& p, double weight,
                 Eigen::VectorXd& f, Eigen::MatrixXd* K) {
  for (const GroundSpring& s : model.springs) {
    const double k[3] = {s.kx, s.ky, s.ktheta};
    for (int c = 0; c < 3; ++c) {
      const int i = 3 * s.node + c;
      f[i] += k[c] * p[i];
      if (K) (*K)(i, i) += weight * k[c];
    }
  }
}

}  // namespace

void internal_force(const BeamModel& model, const Eigen::VectorXd& p, Eigen::VectorXd& f,
                    Eigen::MatrixXd* K) {
  f.setZero(model.dofs());
  if (K) K->setZero(model.dofs(), model.dofs());
  for (const BeamElement& el : model.elements) {
    const Vec6 pe = element_dofs(el, p);
    const Vec6 fe = internal_force(el, pe);
    if (K) {
      const Mat6 Ke = tangent_stiffness(el, pe);
      scatter(el, fe, &Ke, f, K);
    } else {
      scatter(el, fe, nullptr, f, nullptr);
    }
  }
  add_springs(model, p, 1.0, f, K);
}

void midpoint_internal_force(const BeamModel& model, const Eigen::VectorXd& p_t,
                             const Eigen::VectorXd& p_next, Eigen::VectorXd& f,
                             Eigen::MatrixXd* K) {
  f.setZero(model.dofs());
  if (K) K->setZero(model.dofs(), model.dofs());
  for (const BeamElement& el : model.elements) {
    Mat6 Ke;
    const Vec6 fe = midpoint_internal_force(el, element_dofs(el, p_t), element_dofs(el, p_next),
                                            K ? &Ke : nullptr);
    scatter(el, fe, K ? &Ke : nullptr, f, K);
  }
  add_springs(model, 0.5 * (p_t + p_next), 0.5, f, K);
}

Eigen::VectorXd applied_loads(const BeamModel& model, double t) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(model.dofs());
  for (const NodalLoad& load : model.loads) {
    if (t < load.t_start || t > load.t_end) continue;
    f[3 * load.node] += load.fx;
    f[3 * load.node + 1] += load.fy;
    f[3 * load.node + 2] += load.moment;
  }
  return f;
}

Eigen::VectorXd gravity_loads(const BeamModel& model) {
  const Eigen::VectorXd m = lumped_mass(model);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(model.dofs());
  for (int n = 0; n < static_cast<int>(model.nodes.size()); ++n) {
    f[3 * n] = m[3 * n] * model.gravity.x();
    f[3 * n + 1] = m[3 * n + 1] * model.gravity.y();
  }
  return f;
}

double model_extent(const BeamModel& model) {
  if (model.nodes.empty()) return 0.0;
  Vec2 lo = model.nodes[0], hi = model.nodes[0];
  for (const Vec2& x : model.nodes) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  return (hi - lo).norm();
}

double last_load_time(const BeamModel& model) {
  double t = 0.0;
  for (const NodalLoad& load : model.loads) t = std::max(t, load.t_end);
  return t;
}

Energy energy(const BeamModel& model, const BeamState& state) {
  Energy e;
  const Eigen::VectorXd m = lumped_mass(model);
  e.kinetic = 0.5 * state.v.dot(m.cwiseProduct(state.v));
  for (const BeamElement& el : model.elements) e.strain += strain_energy(el, element_dofs(el, state.p));
  for (const GroundSpring& s : model.springs) {
    const double u = state.p[3 * s.node], v = state.p[3 * s.node + 1], th = state.p[3 * s.node + 2];
    e.strain += 0.5 * (s.kx * u * u + s.ky * v * v + s.ktheta * th * th);
  }
  // V = -sum m g.d, the work gravity would do back to the initial configuration.
  e.gravity = -gravity_loads(model).dot(state.p);
  return e;
}

double angular_momentum(const BeamModel& model, const BeamState& state, const Vec2& origin) {
  const Eigen::VectorXd m = lumped_mass(model);
  double L = 0.0;
  for (int n = 0; n < static_cast<int>(model.nodes.size()); ++n) {
    const Vec2 r = model.nodes[n] + state.p.segment<2>(3 * n) - origin;
    const Vec2 v = state.v.segment<2>(3 * n);
    L += m[3 * n] * (r.x() * v.y() - r.y() * v.x()) + m[3 * n + 2] * state.v[3 * n + 2];
  }
  return L;
}

}  // namespace aeroel::structure
