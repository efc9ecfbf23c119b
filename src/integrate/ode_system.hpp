#pragma once
// What the integrators need from the equations they advance: a first-order system y' = f(t, y)
// of fixed (or, with Eigen::Dynamic, run-time) size. The occupant's 36 position coordinates
// (with unit quaternions) and 29 velocities form one such state.
#include <concepts>

#include <Eigen/Core>

namespace seatsim {

// What accept() reports about f at the accepted point (see the contract below).
enum class AcceptEffect { none, derivative_changed, discontinuous };

template <class S>
using StateOf = Eigen::Matrix<double, S::kSize, 1>;

// Contract:
//  - derivative(t, y, dydt): fills dydt = f(t, y) (t in s). Must not allocate; may be costly
//    (the integrators count calls). History-dependent parts (contact and belt hysteresis) are
//    frozen within a step and change only in accept().
//  - project(y): puts y back on its constraint manifold (renormalises quaternions); the state
//    accept() receives is projected. Dormand-Prince calls it on every trial's end state, accepted
//    or not, before the FSAL evaluation there (dormand_prince.hpp); Adams-Moulton and RK4 on a
//    passing trial's end state, before f is evaluated there; the driver on the other methods'
//    accepted states (Chebyshev RKC), before accept(). So it must be a pure function of y.
//  - accept(t, y): called once after each accepted step with the projected state; commits the
//    hysteresis states. It may return void, or bool: true says the derivative at (t, y) changed
//    discontinuously (a contact closed, a hinge formed), so the integrator re-evaluates f there
//    (and the Adams method restarts, since its history no longer describes one smooth f), or an
//    AcceptEffect: derivative_changed says the commit moved f at (t, y) (a state updated at
//    accepted steps, as the belts' quasi-static slide) without making the past history wrong:
//    f is re-evaluated there (Dormand-Prince's first stage, FSAL, would otherwise be the
//    pre-commit value, and the error estimate of the next step sees the jump as h |df|: on
//    cami-sled 3 of 4 rejected steps) and the Adams history goes on.
//  - With kSize == Eigen::Dynamic the system also gives size(); buffers are sized once.
template <class S>
concept OdeSystem =
    requires(S& s, double t, const StateOf<S>& y, StateOf<S>& x) {
      { S::kSize } -> std::convertible_to<int>;
      s.derivative(t, y, x);
      s.project(x);
      s.accept(t, y);
    } &&
    (S::kSize != Eigen::Dynamic || requires(const S& s) {
      { s.size() } -> std::convertible_to<Eigen::Index>;
    });

// Optional stage outputs: a system with `using Outputs = Eigen::Matrix<double, N, 1>` and
// `void outputs(Outputs& g)` gives, right after each derivative(), quantities g(t, y) of that
// evaluation (accelerations, joint and belt loads). Dormand-Prince keeps them per stage and gives
// them inside an accepted step as the time derivative of its continuous extension applied to the
// quadrature z' = g (dormand_prince.hpp): an observer samples g at any time of the step without
// evaluating the system again. Other methods ignore them.
struct NoOutputs {};
template <class S>
struct OutputsOfImpl {
  using type = NoOutputs;
};
template <class S>
  requires requires { typename S::Outputs; }
struct OutputsOfImpl<S> {
  using type = typename S::Outputs;
};
template <class S>
using OutputsOf = typename OutputsOfImpl<S>::type;
template <class S>
concept HasStageOutputs = requires(S& s, typename S::Outputs& g) { s.outputs(g); };

template <OdeSystem S>
Eigen::Index state_size(const S& s) {
  if constexpr (S::kSize == Eigen::Dynamic) {
    return static_cast<Eigen::Index>(s.size());
  } else {
    return S::kSize;
  }
}

}  // namespace seatsim
