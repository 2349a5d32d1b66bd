#include "sim/time/stiff_solve.hpp"

#include <Eigen/Core>
#include <unsupported/Eigen/IterativeSolvers>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace ghostflow::sim::detail {

// A = I - c J as an Eigen operator that only knows its product (Eigen's "matrix-free solvers"
// recipe): GMRES needs nothing else.
class StepOperator;

}  // namespace ghostflow::sim::detail

namespace Eigen::internal {
template <>
struct traits<ghostflow::sim::detail::StepOperator> : public traits<Eigen::SparseMatrix<double>> {};
}  // namespace Eigen::internal

namespace ghostflow::sim::detail {

class StepOperator : public Eigen::EigenBase<StepOperator> {
 public:
  using Scalar = double;
  using RealScalar = double;
  using StorageIndex = int;
  enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic, IsRowMajor = false };

  StepOperator(VelocityField& field, const Positions& x, double c)
      : field_(field), x_(x), c_(c), n_(Eigen::Index(3 * x.size())) {}
  Eigen::Index rows() const { return n_; }
  Eigen::Index cols() const { return n_; }
  template <typename Rhs>
  Eigen::Product<StepOperator, Rhs, Eigen::AliasFreeProduct> operator*(const Eigen::MatrixBase<Rhs>& v) const {
    return Eigen::Product<StepOperator, Rhs, Eigen::AliasFreeProduct>(*this, v.derived());
  }

  // out = v - c J v, over the flat coordinates 3 node + component. Zero for a zero v without
  // the field's work: Eigen's GMRES forms its first residual b - A x0 even from x0 = 0.
  void apply(const Eigen::VectorXd& v, Eigen::VectorXd& out) const {
    if (v.squaredNorm() == 0) {
      out.setZero(n_);
      return;
    }
    const std::size_t nn = x_.size();
    v_.resize(nn);
    for (std::size_t i = 0; i < nn; ++i) v_[i] = v.segment<3>(Eigen::Index(3 * i));
    field_.linear_response(x_, v_, w_);
    out.resize(n_);
    for (std::size_t i = 0; i < nn; ++i) out.segment<3>(Eigen::Index(3 * i)) = v_[i] - c_ * w_[i];
  }

 private:
  VelocityField& field_;
  const Positions& x_;
  double c_;
  Eigen::Index n_;
  mutable std::vector<Vec3> v_, w_;
};

}  // namespace ghostflow::sim::detail

namespace Eigen::internal {
template <typename Rhs>
struct generic_product_impl<ghostflow::sim::detail::StepOperator, Rhs, SparseShape, DenseShape, GemvProduct>
    : generic_product_impl_base<ghostflow::sim::detail::StepOperator, Rhs,
                                generic_product_impl<ghostflow::sim::detail::StepOperator, Rhs>> {
  using Scalar = typename Product<ghostflow::sim::detail::StepOperator, Rhs>::Scalar;
  template <typename Dest>
  static void scaleAndAddTo(Dest& dst, const ghostflow::sim::detail::StepOperator& lhs, const Rhs& rhs,
                            const Scalar& alpha) {
    Eigen::VectorXd out;
    lhs.apply(rhs, out);
    dst += alpha * out;
  }
};
}  // namespace Eigen::internal

namespace ghostflow::sim {

LinearSolveReport solve_stiff_system(VelocityField& field, const Positions& x, double c, const std::vector<Vec3>& b,
                                     double tolerance, int max_iterations, std::vector<Vec3>& k) {
  const std::size_t nn = x.size();
  Eigen::VectorXd rhs(Eigen::Index(3 * nn));
  for (std::size_t i = 0; i < nn; ++i) rhs.segment<3>(Eigen::Index(3 * i)) = b[i];
  LinearSolveReport report;
  if (!rhs.allFinite()) {  // nothing to iterate on: a failed solve that says why
    report.residual = std::numeric_limits<double>::quiet_NaN();
    report.converged = false;
    return report;
  }
  max_iterations = std::max(1, max_iterations);

  const detail::StepOperator A(field, x, c);
  Eigen::GMRES<detail::StepOperator, Eigen::IdentityPreconditioner> gmres;
  gmres.setTolerance(tolerance);
  gmres.setMaxIterations(max_iterations);
  // Restarts lose the Krylov space; a stiff step needs ~100 iterations, and a basis of 100 vectors
  // of 3 x nodes doubles is small next to the fluid grid.
  gmres.set_restart(std::min(max_iterations, 100));
  gmres.compute(A);
  const double bn = rhs.norm();
  Eigen::VectorXd sol;
  // Warm start: GMRES solves for the guess's correction, A d = b - A g, from zero, to the
  // tolerance rescaled by |b| / |b - A g| (Eigen's stops at tolerance x its first residual), so
  // that the criterion stays |b - A k| <= tolerance x |b| and the guess's product is made once.
  std::optional<Eigen::VectorXd> guess;
  if (k.size() == nn && bn > 0) {
    guess.emplace(rhs.size());
    for (std::size_t i = 0; i < nn; ++i) guess->segment<3>(Eigen::Index(3 * i)) = k[i];
    if (!guess->allFinite() || guess->squaredNorm() == 0) guess.reset();
  }
  Eigen::VectorXd r0;
  double r0_norm = 0;
  if (guess) {
    A.apply(*guess, r0);
    r0 = rhs - r0;
    r0_norm = r0.norm();
    report.iterations = 1;  // the guess's product
    if (!(r0_norm < bn)) guess.reset();  // worse than zero: start from zero
  }
  if (!guess) {
    sol = gmres.solve(rhs);
    report.iterations += int(gmres.iterations());
    report.residual = gmres.error();
  } else if (r0_norm <= tolerance * bn) {
    sol = *guess;  // already within the tolerance: nothing to iterate
    report.residual = r0_norm / bn;
  } else {
    gmres.setTolerance(tolerance * bn / r0_norm);
    sol = *guess + gmres.solve(r0);
    report.iterations += int(gmres.iterations());
    report.residual = gmres.error() * r0_norm / bn;
  }
  if (!(bn > 0)) report.residual = 0;
  // Far below the default tolerance GMRES's recurrence can run ahead of the true residual (the
  // round-off of its basis, and the central-difference derivative of some force terms, which makes
  // the operator linear to ~1e-10 only): there the residual is recomputed, at one more product.
  if (tolerance < 1e-8 && bn > 0 && sol.allFinite()) {
    Eigen::VectorXd Ak;
    A.apply(sol, Ak);
    report.residual = (rhs - Ak).norm() / bn;
  }
  // The slack: GMRES met tolerance x |b| / |r0|, which times |r0| / |b| may round one ulp above.
  report.converged = sol.allFinite() && std::isfinite(report.residual) && report.residual <= tolerance * (1 + 1e-9);
  k.resize(nn);
  for (std::size_t i = 0; i < nn; ++i) k[i] = sol.segment<3>(Eigen::Index(3 * i));
  return report;
}

}  // namespace ghostflow::sim
