// The visible interval of one plot axis, and the maths of zooming and panning it. Positions on the
// axis are "units": 0 at `lo`, 1 at `hi`, linear in the value or in its log10 on a log axis.
#pragma once

namespace kinelab::plot {

struct AxisRange {
  double lo = 0.0, hi = 1.0;  ///< data values; both > 0 on a log axis
  bool log = false;

  /// Where `value` sits: 0 at lo, 1 at hi (outside [0, 1] off the visible part). NaN for a value
  /// <= 0 on a log axis, which has no place on it.
  double toUnit(double value) const;
  double fromUnit(double unit) const;
  bool operator==(const AxisRange&) const = default;
};

/// AxisRange::toUnit with the ends' coordinates taken once: for the loops over every logged step.
class UnitMapping {
 public:
  explicit UnitMapping(const AxisRange& range);
  double operator()(double value) const;

 private:
  bool log_;
  double lo_, span_;  ///< in the axis's coordinate (the value, or its log10)
};

/// The extent of values on an axis, taken one at a time (non-finite ones, and those <= 0 on a log
/// axis, are skipped), and the range that shows it.
class Extent {
 public:
  explicit Extent(bool log) : log_(log) {}
  void add(double value);
  /// The range that shows the values with `pad` of the span to spare on each side. No value, or
  /// all equal: a unit-wide range about them (a decade either side on a log axis).
  AxisRange range(double pad) const;

 private:
  bool log_;
  double lo_, hi_;  ///< the values' (a log's minimum is the minimum's log: none is taken per value)
  bool any_ = false;
};

/// Zoomed by `factor` (0.5: half the span, so twice the detail) about the point at `about_unit`,
/// which stays where it is on screen. factor must be > 0.
AxisRange zoomAbout(const AxisRange& range, double factor, double about_unit);
/// Moved by `delta_unit` of its span (a drag of dx pixels to the right over a w pixel axis shows
/// earlier data: pass -dx / w).
AxisRange panBy(const AxisRange& range, double delta_unit);
/// The part between two unit positions, in either order (a box zoom). The span never falls below
/// 1e-12 of the range's magnitude, so a click without a drag cannot make an empty axis.
AxisRange between(const AxisRange& range, double unit_a, double unit_b);

}  // namespace kinelab::plot
