// 3-vectors of formulas and the numeric axes that act on them: the geometry the spherical-wrist
// IK formulas are written in. Numbers within kZeroCoefficient of 0 or of +-1 are folded, so an axis
// along z gives r13, not 0*r11 + 0*r12 + 1*r13.
#pragma once

#include <Eigen/Core>
#include <array>
#include <utility>
#include <vector>

#include "formula.hpp"

namespace kinelab::symbolic {

using FormulaVector = std::array<Formula, 3>;

/// sum of k * f over the terms, zero terms left out and the numbers among the f added into one
/// (a constant term is written with the formula "1").
Formula combination(const std::vector<std::pair<double, Formula>>& terms);
/// a * b, zero when either is, the other when one is "1".
Formula times(const Formula& a, const Formula& b);

/// Three symbols "ux", "uy", "uz" (LaTeX u_{x}, ...) for `stem` "u"; `latex_stem` replaces the
/// stem in LaTeX ("t^{(1)}" for "t1").
FormulaVector vectorSymbols(const std::string& stem, const std::string& latex_stem = {});
/// a + b for a vector of formulas and a vector of numbers.
FormulaVector plus(const FormulaVector& a, const Eigen::Vector3d& b);

Formula dot(const Eigen::Vector3d& w, const FormulaVector& a);
/// a^T M b, the terms M leaves out not written.
Formula bilinear(const Eigen::Matrix3d& M, const FormulaVector& a, const FormulaVector& b);
/// w . (a x b): the component of a x b along w.
Formula tripleProduct(const Eigen::Vector3d& w, const FormulaVector& a, const FormulaVector& b);
/// sum of k_i * f_i, each k_i a vector of numbers: the linear combination of numeric vectors.
FormulaVector combination(const std::vector<std::pair<Eigen::Vector3d, Formula>>& terms);

/// Rot(w, -angle) x by Rodrigues' formula: x turned back by a joint's angle about its axis w.
FormulaVector turnedBack(const Eigen::Vector3d& w, const Formula& angle, const FormulaVector& x);

/// Subproblem 1's angle about w (through the origin) that turns a onto b: atan2(w . (a x b), a . b -
/// (w . a)(w . b)). Undefined (0/0 in atan2) when either lies on the axis.
Formula angleOnto(const Eigen::Vector3d& w, const FormulaVector& a, const FormulaVector& b);
/// The same for a vector of numbers a: both arguments are then linear in b.
Formula angleOnto(const Eigen::Vector3d& w, const Eigen::Vector3d& a, const FormulaVector& b);

}  // namespace kinelab::symbolic
