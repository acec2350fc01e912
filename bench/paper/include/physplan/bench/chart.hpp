// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A small chart component on lib's Svg writer, for the report's figures (figures.hpp): a chart
/// is a canvas with a title, a legend and one or more plots; a plot is an area with an x and a
/// y axis, each linear, log10, or (x only) a row of categories. The figures draw bars, boxes,
/// points and step lines into plots with the plots' mappings. A new figure (e.g. a cost against
/// time) is a new function in figures.cpp: a Chart, a Plot with two value axes, step lines.
///
/// Coordinates are the canvas's pixels with y up (Svg's world = pixels); text is escaped.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "physplan/svg.hpp"

namespace physplan::bench {

/// One axis of a plot: its kind, its range, its title and (for categories) their names.
struct Axis {
  /// Linear, log10, or a row of named categories (x only).
  enum class Kind { kLinear, kLog, kCategories };
  Kind kind = Kind::kLinear;  ///< linear by default
  ///@{
  double low = 0.0, high = 1.0;  ///< the range (kLog: powers of ten; kCategories: 0, n)
  ///@}
  std::string title;                    ///< with its unit: "planning time [s]"
  std::vector<std::string> categories;  ///< kCategories: the names, in order

  /// A linear axis from `low` to `high` widened to round steps (about 5), `headroom` of the range
  /// added on top unless `fixed_high` is given.
  static Axis linear(double low, double high, std::string title, double headroom = 0.0,
                     std::optional<double> fixed_high = std::nullopt);
  /// A log axis over whole decades covering [low, high] (both > 0), or ending at `high` itself
  /// (e.g. at a time limit) when `whole_decades` is false.
  static Axis log(double low, double high, std::string title, bool whole_decades = true);
  /// A categories axis over `names` (0 to n, one unit a category).
  static Axis categories_of(std::vector<std::string> names, std::string title = "");

  double fraction(double v) const;  ///< 0 at low, 1 at high (kCategories: v in [0, n])
  /// The values of the labelled ticks (log: the decades, and 2 and 5 of each over two decades or
  /// less), and of the unlabelled minor grid lines (log: the other multiples, or 2 and 5).
  ///@{
  std::vector<double> ticks() const;
  std::vector<double> minor_ticks() const;
  ///@}
  /// A tick's label, and the power of ten (a multiple of 3) a linear axis's labels are divided
  /// by when its values are large or small (0: none).
  ///@{
  int exponent() const;
  std::string label(double v) const;
  ///@}
};

/// The place of item `index` of `count` in category `category` of a categories axis: its left
/// edge and its width, in category units (0.8 of the category shared, 0.1 free at each side).
std::pair<double, double> category_slot(std::size_t category, std::size_t index, std::size_t count);

/// A rectangle of the canvas, in pixels with y up.
struct Area {
  /// Its edges.
  ///@{
  double left = 0.0, bottom = 0.0, right = 0.0, top = 0.0;
  ///@}
};

/// A plot: an area of a chart's canvas with an x and a y axis, mapping values to pixels.
class Plot {
 public:
  /// Draws into `svg` within `area`.
  Plot(Svg& svg, Area area, Axis x, Axis y);
  double x(double v) const;  ///< a value's pixel column
  double y(double v) const;  ///< a value's pixel row (y up)
  /// The area and the two axes.
  ///@{
  const Area& area() const { return area_; }
  const Axis& x_axis() const { return x_; }
  const Axis& y_axis() const { return y_; }
  ///@}
  /// Grid lines, ticks, tick labels and the axes' titles; category names centred in their slot.
  void draw_axes(const std::string& heading = "");
  /// A dashed horizontal (or vertical) line at a value with a label at its end: the time limit.
  ///@{
  void reference_y(double v, const std::string& label, const std::string& colour = "#b22");
  void reference_x(double v, const std::string& label, const std::string& colour = "#b22");
  ///@}

 private:
  Svg& svg_;
  Area area_;
  Axis x_, y_;
};

/// A legend line: a coloured square and its label.
struct LegendEntry {
  /// The label and its colour (CSS, e.g. "#1f77b4").
  ///@{
  std::string label, colour;
  ///@}
};

/// A figure: a canvas of `width` x `height` pixels with a title, plots and a legend.
class Chart {
 public:
  /// An empty canvas with the title at its top.
  Chart(double width, double height, const std::string& title);
  /// The canvas to draw plots on, and its size in pixels.
  ///@{
  Svg& svg() { return svg_; }
  double width() const { return width_; }
  double height() const { return height_; }
  ///@}
  /// A column of coloured squares with their labels from (x, top) downwards; `notes` below it,
  /// grey. Returns the row below the last line.
  double legend(double x, double top, const std::vector<LegendEntry>& entries,
                const std::vector<std::string>& notes = {});
  /// A text at (x, y), `size_px` high; `content` is escaped.
  void text(double x, double y, const std::string& content, int size_px,
            const std::string& style = "");
  void save(const std::string& file) const;  ///< write_text (format.hpp)

 private:
  double width_, height_;
  Svg svg_;
};

/// The attribute that turns a text about (x, y) to read upwards.
std::string upwards(const Svg& svg, double x, double y);

}  // namespace physplan::bench
