// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A tiny SVG writer for pictures of planar worlds: obstacles, trees, paths. World coordinates
/// (y up) are mapped onto a canvas (y down). Drawing lives here and in the programs that draw,
/// never inside an algorithm.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "physplan/types.hpp"

namespace physplan {

/// Text made safe as XML character data or a double-quoted attribute value (SVG, HTML): & < > "
/// escaped.
std::string xml_escape(const std::string& text);

/// An SVG picture being drawn in world coordinates; str() or save() writes it.
class Svg {
 public:
  /// The world box [x_min, x_max] x [y_min, y_max] is drawn `width_px` pixels wide.
  Svg(Real x_min, Real y_min, Real x_max, Real y_max, int width_px = 600);

  /// `style` is SVG presentation attributes, e.g. R"(fill="#888" stroke="none")".
  void rect(Real x0, Real y0, Real x1, Real y1, const std::string& style);
  /// The other shapes, in world coordinates; `style` as for rect(). A polyline is open, a polygon
  /// closed.
  ///@{
  void circle(Real cx, Real cy, Real r, const std::string& style);
  void line(Real x0, Real y0, Real x1, Real y1, const std::string& style);
  void polyline(const std::vector<std::pair<Real, Real>>& points, const std::string& style);
  void polygon(const std::vector<std::pair<Real, Real>>& points, const std::string& style);
  ///@}
  /// A text at world (x, y), 12 px (or `size_px`) high, sans-serif; `text` is escaped here (it
  /// may come from a scene file or the command line), `style` is markup and is not.
  ///@{
  void text(Real x, Real y, const std::string& text, const std::string& style = "");
  void text(Real x, Real y, const std::string& text, int size_px, const std::string& style);
  ///@}
  /// Raw SVG markup, in canvas pixels (for animation elements and the like).
  void raw(const std::string& markup) { body_ += markup; }

  /// World x and y to canvas pixels, and pixels per world unit.
  ///@{
  Real px(Real x) const { return (x - x_min_) * scale_; }
  Real py(Real y) const { return (y_max_ - y) * scale_; }
  Real scale() const { return scale_; }
  ///@}

  /// The whole SVG document (a white background under what was drawn).
  std::string str() const;
  /// Writes the picture; throws std::runtime_error naming the file if it cannot be written.
  void save(const std::string& path) const;

 private:
  Real x_min_, y_max_, scale_;  ///< the top-left corner of the world box, and pixels per unit
  int width_px_, height_px_;
  std::string body_;
};

}  // namespace physplan
