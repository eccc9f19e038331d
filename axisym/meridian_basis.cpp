#include "axisym/meridian_basis.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace bendcap::axisym {

MeridianBasis::MeridianBasis(int intervals, double filter_alpha) : intervals_(intervals), filter_(intervals + 1) {
  if (intervals < 4) throw std::invalid_argument("MeridianBasis: at least 4 intervals (got " + std::to_string(intervals) + ")");
  for (int k = 0; k <= intervals_; ++k) filter_(k) = std::exp(-filter_alpha * std::pow(double(k) / intervals_, 16));
  analysis_even_ = analysis(Parity::even);
  analysis_odd_ = analysis(Parity::odd);
}

double MeridianBasis::theta(int j) const { return std::numbers::pi * j / intervals_; }

double MeridianBasis::mode(Parity parity, int k, double th, int derivative) const {
  const double kt = k * th;
  const double kd = std::pow(double(k), derivative);
  if (parity == Parity::even) {
    const double weight = (k == 0 || k == intervals_) ? 0.5 : 1.0;
    // d^n/dtheta^n cos(k theta) cycles through cos, -sin, -cos.
    switch (derivative) {
      case 0: return weight * std::cos(kt);
      case 1: return -weight * kd * std::sin(kt);
      case 2: return -weight * kd * std::cos(kt);
    }
  } else {
    if (k == 0 || k == intervals_) return 0.0;
    switch (derivative) {
      case 0: return std::sin(kt);
      case 1: return kd * std::cos(kt);
      case 2: return -kd * std::sin(kt);
    }
  }
  throw std::invalid_argument("MeridianBasis: derivative order must be 0, 1 or 2");
}

Eigen::MatrixXd MeridianBasis::analysis(Parity parity) const {
  // DCT-I: a_k = (2/N) sum_j c_j f_j cos(k theta_j); DST-I: b_k = (2/N) sum_j f_j sin(k theta_j).
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(intervals_ + 1, intervals_ + 1);
  for (int k = 0; k <= intervals_; ++k) {
    for (int j = 0; j <= intervals_; ++j) {
      const double c_j = (j == 0 || j == intervals_) ? 0.5 : 1.0;
      const double basis = parity == Parity::even ? c_j * std::cos(k * theta(j)) : std::sin(k * theta(j));
      A(k, j) = 2.0 / intervals_ * basis * filter_(k);
    }
  }
  if (parity == Parity::odd) {
    A.row(0).setZero();
    A.row(intervals_).setZero();
  }
  return A;
}

Eigen::MatrixXd MeridianBasis::evaluation(Parity parity, const std::vector<double>& thetas, int derivative) const {
  Eigen::MatrixXd modes(thetas.size(), intervals_ + 1);
  for (size_t i = 0; i < thetas.size(); ++i)
    for (int k = 0; k <= intervals_; ++k) modes(static_cast<Eigen::Index>(i), k) = mode(parity, k, thetas[i], derivative);
  return modes * (parity == Parity::even ? analysis_even_ : analysis_odd_);
}

Eigen::MatrixXd MeridianBasis::node_derivative(Parity parity, int derivative) const {
  std::vector<double> thetas(intervals_ + 1);
  for (int j = 0; j <= intervals_; ++j) thetas[j] = theta(j);
  return evaluation(parity, thetas, derivative);
}

Eigen::VectorXd MeridianBasis::coefficients(Parity parity, const Eigen::VectorXd& values) const {
  return (parity == Parity::even ? analysis_even_ : analysis_odd_) * values;
}

double MeridianBasis::evaluate(Parity parity, const Eigen::VectorXd& coefficients, double th) const {
  double sum = 0.0;
  for (int k = 0; k <= intervals_; ++k) sum += coefficients(k) * mode(parity, k, th, 0);
  return sum;
}

}  // namespace bendcap::axisym
