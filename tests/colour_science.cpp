// WCAG contrast, Machado et al. (2009) colour-vision simulation and CIEDE2000, for the tests.
#include "colour_science.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace kinelab::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

double toLinear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
double toSrgb(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}
Eigen::Vector3d linear(const Eigen::Vector3d& srgb) {
  return srgb.unaryExpr([](double c) { return toLinear(c); });
}

/// CIELAB (D65) of an sRGB colour.
Eigen::Vector3d lab(const Eigen::Vector3d& srgb) {
  Eigen::Matrix3d to_xyz;
  to_xyz << 0.4124, 0.3576, 0.1805, 0.2126, 0.7152, 0.0722, 0.0193, 0.1192, 0.9505;
  const Eigen::Vector3d xyz = to_xyz * linear(srgb);
  const Eigen::Vector3d white(0.95047, 1.0, 1.08883);
  const auto f = [](double t) {
    constexpr double d = 6.0 / 29.0;
    return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29.0;
  };
  const double fx = f(xyz.x() / white.x()), fy = f(xyz.y() / white.y()), fz = f(xyz.z() / white.z());
  return {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
}

double degrees(double radians) { return radians * 180.0 / kPi; }
double radians(double degrees) { return degrees * kPi / 180.0; }
double hueDegrees(double b, double a) {
  const double h = degrees(std::atan2(b, a));
  return h < 0 ? h + 360 : h;
}

}  // namespace

double relativeLuminance(const Eigen::Vector3d& srgb) {
  return Eigen::Vector3d(0.2126, 0.7152, 0.0722).dot(linear(srgb));
}

double contrastRatio(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double la = relativeLuminance(a), lb = relativeLuminance(b);
  return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

Eigen::Vector3d simulated(const Eigen::Vector3d& srgb, Vision vision) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  switch (vision) {  // Machado et al. 2009, table for severity 1.0, on linear RGB
    case Vision::Protanopia:
      m << 0.152286, 1.052583, -0.204868, 0.114503, 0.786281, 0.099216, -0.003882, -0.048116, 1.051998;
      break;
    case Vision::Deuteranopia:
      m << 0.367322, 0.860646, -0.227968, 0.280085, 0.672501, 0.047413, -0.011820, 0.042940, 0.968881;
      break;
    case Vision::Tritanopia:
      m << 1.255528, -0.076749, -0.178779, -0.078411, 0.930809, 0.147602, 0.004733, 0.691367, 0.303900;
      break;
    case Vision::Normal: break;
  }
  return (m * linear(srgb)).unaryExpr([](double c) { return toSrgb(c); });
}

double ciede2000(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return ciede2000Lab(lab(a), lab(b)); }

double ciede2000Lab(const Eigen::Vector3d& l1, const Eigen::Vector3d& l2) {
  const double c1 = std::hypot(l1.y(), l1.z()), c2 = std::hypot(l2.y(), l2.z()), c_mean = (c1 + c2) / 2;
  const double g = 0.5 * (1 - std::sqrt(std::pow(c_mean, 7) / (std::pow(c_mean, 7) + std::pow(25.0, 7))));
  const double a1 = (1 + g) * l1.y(), a2 = (1 + g) * l2.y();
  const double c1p = std::hypot(a1, l1.z()), c2p = std::hypot(a2, l2.z());
  const double h1 = hueDegrees(l1.z(), a1), h2 = hueDegrees(l2.z(), a2);
  double dh = 0.0;
  if (c1p * c2p != 0.0) {
    dh = h2 - h1;
    if (dh > 180) dh -= 360;
    if (dh < -180) dh += 360;
  }
  const double dL = l2.x() - l1.x(), dC = c2p - c1p, dH = 2 * std::sqrt(c1p * c2p) * std::sin(radians(dh / 2));
  const double L_mean = (l1.x() + l2.x()) / 2, cp_mean = (c1p + c2p) / 2;
  double h_mean = h1 + h2;
  if (c1p * c2p != 0.0) {
    h_mean = std::abs(h1 - h2) <= 180 ? (h1 + h2) / 2 : h1 + h2 < 360 ? (h1 + h2 + 360) / 2 : (h1 + h2 - 360) / 2;
  }
  const double t = 1 - 0.17 * std::cos(radians(h_mean - 30)) + 0.24 * std::cos(radians(2 * h_mean)) +
                   0.32 * std::cos(radians(3 * h_mean + 6)) - 0.20 * std::cos(radians(4 * h_mean - 63));
  const double d_theta = 30 * std::exp(-std::pow((h_mean - 275) / 25, 2));
  const double rc = 2 * std::sqrt(std::pow(cp_mean, 7) / (std::pow(cp_mean, 7) + std::pow(25.0, 7)));
  const double sl = 1 + 0.015 * std::pow(L_mean - 50, 2) / std::sqrt(20 + std::pow(L_mean - 50, 2));
  const double sc = 1 + 0.045 * cp_mean, sh = 1 + 0.015 * cp_mean * t;
  const double rt = -std::sin(radians(2 * d_theta)) * rc;
  return std::sqrt(std::pow(dL / sl, 2) + std::pow(dC / sc, 2) + std::pow(dH / sh, 2) + rt * (dC / sc) * (dH / sh));
}

}  // namespace kinelab::test
