#pragma once
// Fixed-size linear time-invariant filters discretised exactly (zero-order hold on the input):
//   x[k+1] = Phi x[k] + Gamma u[k],  Phi = exp(A dt),  Gamma = integral_0^dt exp(A s) ds B.
// Both come from one exponential of the augmented matrix [[A B],[0 0]] dt (Van Loan). The
// discretisation runs once at construction; step() is a fixed-size matrix-vector product.
#include <Eigen/Core>
#include <cmath>

namespace rotorsim::math {

/// Matrix exponential by scaling and squaring with a Taylor series (small fixed-size matrices).
template <int N>
Eigen::Matrix<double, N, N> expm(const Eigen::Matrix<double, N, N>& M) {
  const double norm = M.cwiseAbs().rowwise().sum().maxCoeff();
  int squarings = 0;
  if (norm > 0.5) squarings = static_cast<int>(std::ceil(std::log2(norm / 0.5)));
  const Eigen::Matrix<double, N, N> X = M / std::ldexp(1.0, squarings);
  Eigen::Matrix<double, N, N> term = Eigen::Matrix<double, N, N>::Identity();
  Eigen::Matrix<double, N, N> sum = term;
  for (int k = 1; k <= 20; ++k) {  // ||X|| <= 0.5: 20 terms reach far below double precision
    term = term * X / static_cast<double>(k);
    sum += term;
  }
  for (int i = 0; i < squarings; ++i) sum = sum * sum;
  return sum;
}

/// Single-input LTI filter with N states, discretised exactly for step dt.
template <int N>
class DiscreteLti {
 public:
  using Mat = Eigen::Matrix<double, N, N>;
  using Vec = Eigen::Matrix<double, N, 1>;
  DiscreteLti() = default;
  DiscreteLti(const Mat& A, const Vec& B, double dt) : A_(A), B_(B) {
    Eigen::Matrix<double, N + 1, N + 1> aug = Eigen::Matrix<double, N + 1, N + 1>::Zero();
    aug.template topLeftCorner<N, N>() = A * dt;
    aug.template topRightCorner<N, 1>() = B * dt;
    const Eigen::Matrix<double, N + 1, N + 1> e = expm<N + 1>(aug);
    Phi_ = e.template topLeftCorner<N, N>();
    Gamma_ = e.template topRightCorner<N, 1>();
  }
  void step(double u) { x_ = Phi_ * x_ + Gamma_ * u; }
  /// Continuous-time state derivative at the current state for input u (rates of the outputs).
  Vec derivative(double u) const { return A_ * x_ + B_ * u; }
  const Vec& state() const { return x_; }
  void set_state(const Vec& x) { x_ = x; }
  void reset() { x_.setZero(); }
  const Mat& phi() const { return Phi_; }
  const Vec& gamma() const { return Gamma_; }

 private:
  Mat A_ = Mat::Zero(), Phi_ = Mat::Identity();
  Vec B_ = Vec::Zero(), Gamma_ = Vec::Zero(), x_ = Vec::Zero();
};

}  // namespace rotorsim::math
