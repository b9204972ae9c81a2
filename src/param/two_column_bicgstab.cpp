#include "param/two_column_bicgstab.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "param/detail/two_column_kernels.h"

namespace hcut {

TwoColumnBicgstabResult two_column_bicgstab(
    const Eigen::SparseMatrix<double, Eigen::RowMajor>& A, const Eigen::MatrixX2d& b, Eigen::MatrixX2d& x,
    const std::function<void(const Eigen::MatrixX2d&, Eigen::MatrixX2d&)>& precondition,
    const TwoColumnBicgstabOptions& options, TwoColumnBicgstabWorkspace* workspace) {
  const Eigen::Index n = b.rows();
  TwoColumnBicgstabResult result;
  TwoColumnBicgstabWorkspace own;
  TwoColumnBicgstabWorkspace& w = workspace ? *workspace : own;
  Eigen::MatrixX2d &r = w.r, &shadow = w.shadow, &p = w.p, &v = w.v, &y = w.y, &s = w.s, &z = w.z, &t = w.t;
  r = b - A * x;
  shadow = r;
  p.setZero(n, 2);
  v.setZero(n, 2);
  s.resize(n, 2);
  double rho[2] = {1, 1}, alpha[2] = {1, 1}, omega[2] = {1, 1}, bound[2], residual[2];
  bool done[2], restart[2] = {false, false};
  const double eps = std::numeric_limits<double>::epsilon();
  for (int c = 0; c < 2; ++c) {
    const double bn = b.col(c).norm();
    bound[c] = options.tolerance * (bn > 0 ? bn : 1.0);
    residual[c] = r.col(c).norm();
    done[c] = residual[c] <= bound[c];
  }
  auto finish = [&](int iterations) {
    result.iterations = iterations;
    result.relative_residual = 0;
    for (int c = 0; c < 2; ++c) {
      const double bn = b.col(c).norm();
      result.relative_residual = std::max(result.relative_residual, residual[c] / (bn > 0 ? bn : 1.0));
    }
    result.converged = done[0] && done[1];
    return result;
  };
  for (int it = 0; it < options.max_iterations; ++it) {
    if (done[0] && done[1]) return finish(it);
    const auto update_direction = [&](int c) {
      if (done[c]) {
        p.col(c).setZero();
        return;
      }
      double rho_new = shadow.col(c).dot(r.col(c));
      if (restart[c] || std::abs(rho_new) < eps * eps * shadow.col(c).squaredNorm()) {
        shadow.col(c) = r.col(c);
        rho_new = r.col(c).squaredNorm();
        p.col(c).setZero(), v.col(c).setZero();
        rho[c] = alpha[c] = omega[c] = 1;
        restart[c] = false;
      }
      const double beta = (rho_new / rho[c]) * (alpha[c] / omega[c]);
      rho[c] = rho_new;
      p.col(c) = r.col(c) + beta * (p.col(c) - omega[c] * v.col(c));
    };
    detail::for_each_column(n, update_direction, options.threads);
    precondition(p, y);
    detail::multiply_two_columns(A, y, v, options.threads);
    const auto half_step = [&](int c) {
      if (done[c]) {
        s.col(c).setZero();
        return;
      }
      const double d = shadow.col(c).dot(v.col(c));
      alpha[c] = d != 0 ? rho[c] / d : 0;
      x.col(c) += alpha[c] * y.col(c);
      s.col(c) = r.col(c) - alpha[c] * v.col(c);
      residual[c] = s.col(c).norm();
      if (residual[c] <= bound[c]) {
        r.col(c) = s.col(c);
        done[c] = true;
        s.col(c).setZero();
      }
    };
    detail::for_each_column(n, half_step, options.threads);
    if (done[0] && done[1]) {
      r = b - A * x;
      bool all = true;
      for (int c = 0; c < 2; ++c) {
        residual[c] = r.col(c).norm();
        if (residual[c] > bound[c]) done[c] = false, restart[c] = true, all = false;
      }
      if (all) return finish(it + 1);
      continue;
    }
    precondition(s, z);
    detail::multiply_two_columns(A, z, t, options.threads);
    const auto full_step = [&](int c) {
      if (done[c]) return;
      const double tt = t.col(c).squaredNorm();
      omega[c] = tt > 0 ? t.col(c).dot(s.col(c)) / tt : 0;
      x.col(c) += omega[c] * z.col(c);
      r.col(c) = s.col(c) - omega[c] * t.col(c);
      residual[c] = r.col(c).norm();
      done[c] = residual[c] <= bound[c];
      if (omega[c] == 0 && !done[c]) omega[c] = 1, restart[c] = true;  // stagnation
    };
    detail::for_each_column(n, full_step, options.threads);
    if (done[0] && done[1]) {
      // The recursive residuals drift from the true ones: a column is done when its true one is.
      r = b - A * x;
      for (int c = 0; c < 2; ++c) {
        residual[c] = r.col(c).norm();
        if (residual[c] > bound[c]) done[c] = false, restart[c] = true;
      }
    }
  }
  return finish(options.max_iterations);
}

}  // namespace hcut
