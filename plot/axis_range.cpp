// Axis ranges: mapping, zoom, pan, box zoom and fitting, linear or logarithmic.
#include "axis_range.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace kinelab::plot {
namespace {

// The axis's own coordinate: the value, or its log10.
double coordinate(double value, bool log) { return log ? (value > 0.0 ? std::log10(value) : std::nan("")) : value; }
double value(double coordinate, bool log) { return log ? std::pow(10.0, coordinate) : coordinate; }

AxisRange fromCoordinates(double a, double b, bool log) {
  // Keep a span the doubles can still resolve (a zoom to nothing would divide by zero later).
  const double minimum = 1e-12 * std::max({std::abs(a), std::abs(b), 1e-300});
  if (b - a < minimum) {
    const double middle = 0.5 * (a + b);
    a = middle - minimum;
    b = middle + minimum;
  }
  return {value(a, log), value(b, log), log};
}

}  // namespace

double AxisRange::toUnit(double v) const { return UnitMapping(*this)(v); }

UnitMapping::UnitMapping(const AxisRange& range)
    : log_(range.log), lo_(coordinate(range.lo, log_)), span_(coordinate(range.hi, log_) - lo_) {}

double UnitMapping::operator()(double v) const { return (coordinate(v, log_) - lo_) / span_; }

double AxisRange::fromUnit(double unit) const {
  const double a = coordinate(lo, log), b = coordinate(hi, log);
  return value(a + unit * (b - a), log);
}

AxisRange zoomAbout(const AxisRange& range, double factor, double about_unit) {
  if (!(factor > 0.0) || !std::isfinite(factor))
    throw std::invalid_argument("zoomAbout: factor " + std::to_string(factor));
  const double a = coordinate(range.lo, range.log), b = coordinate(range.hi, range.log);
  const double fixed = a + about_unit * (b - a);
  return fromCoordinates(fixed - factor * (fixed - a), fixed + factor * (b - fixed), range.log);
}

AxisRange panBy(const AxisRange& range, double delta_unit) {
  const double a = coordinate(range.lo, range.log), b = coordinate(range.hi, range.log);
  const double shift = delta_unit * (b - a);
  return fromCoordinates(a + shift, b + shift, range.log);
}

AxisRange between(const AxisRange& range, double unit_a, double unit_b) {
  const double a = coordinate(range.fromUnit(std::min(unit_a, unit_b)), range.log);
  const double b = coordinate(range.fromUnit(std::max(unit_a, unit_b)), range.log);
  return fromCoordinates(a, b, range.log);
}

void Extent::add(double v) {
  if (!std::isfinite(v) || (log_ && !(v > 0.0))) return;
  lo_ = any_ ? std::min(lo_, v) : v;
  hi_ = any_ ? std::max(hi_, v) : v;
  any_ = true;
}

AxisRange Extent::range(double pad) const {
  if (!any_) return log_ ? AxisRange{1e-1, 1e1, true} : AxisRange{-0.5, 0.5, false};
  double lo = coordinate(lo_, log_), hi = coordinate(hi_, log_);
  if (hi - lo <= 1e-12 * std::max(std::abs(lo), 1.0)) {
    lo -= log_ ? 1.0 : 0.5;
    hi += log_ ? 1.0 : 0.5;
  }
  const double spare = pad * (hi - lo);
  return fromCoordinates(lo - spare, hi + spare, log_);
}

}  // namespace kinelab::plot
