// SPDX-License-Identifier: BSD-3-Clause
// The chart component: see chart.hpp. Sections: axes, plots, charts.
#include "physplan/bench/chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <fmt/format.h>

#include "physplan/bench/format.hpp"

namespace physplan::bench {

namespace {

constexpr const char* kAxisStyle = R"(stroke="#333" stroke-width="1")";
constexpr const char* kGridStyle = R"(stroke="#e4e4e4" stroke-width="1")";
constexpr const char* kMinorGridStyle = R"(stroke="#f2f2f2" stroke-width="1")";
constexpr double kTickPx = 4.0;

// A step of 1, 2, 2.5 or 5 times a power of ten giving about `count` intervals over `range`.
double nice_step(double range, int count) {
  const double raw = range / count;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * magnitude >= raw) return m * magnitude;
  return 10.0 * magnitude;
}

// "⁻¹²" for -12: a power of ten's exponent in superscript digits.
std::string superscript(int n) {
  static const char* const kDigits[10] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string out = n < 0 ? "⁻" : "";
  for (char c : std::to_string(std::abs(n))) out += kDigits[c - '0'];
  return out;
}

}  // namespace

// --- Axes -------------------------------------------------------------------------------------

Axis Axis::linear(double low, double high, std::string title, double headroom,
                  std::optional<double> fixed_high) {
  if (!(high > low)) high = low + 1.0;
  high = fixed_high ? *fixed_high : high + headroom * (high - low);
  const double step = nice_step(high - low, 5);
  Axis a;
  a.kind = Kind::kLinear;
  a.low = std::floor(low / step + 1e-9) * step;
  a.high = std::ceil(high / step - 1e-9) * step;
  a.title = std::move(title);
  return a;
}

Axis Axis::log(double low, double high, std::string title, bool whole_decades) {
  check(low > 0.0 && high > 0.0, "Axis::log: expected positive bounds");
  Axis a;
  a.kind = Kind::kLog;
  a.low = std::pow(10.0, std::floor(std::log10(low) + 1e-9));
  a.high = whole_decades ? std::pow(10.0, std::ceil(std::log10(high) - 1e-9)) : high;
  if (a.high <= a.low) a.high = 10.0 * a.low;
  a.title = std::move(title);
  return a;
}

Axis Axis::categories_of(std::vector<std::string> names, std::string title) {
  Axis a;
  a.kind = Kind::kCategories;
  a.low = 0.0;
  a.high = static_cast<double>(std::max<std::size_t>(1, names.size()));
  a.categories = std::move(names);
  a.title = std::move(title);
  return a;
}

double Axis::fraction(double v) const {
  if (kind == Kind::kLog) {
    const double clamped = std::max(v, low * 1e-3);  // zero and below: far under the axis
    return (std::log10(clamped) - std::log10(low)) / (std::log10(high) - std::log10(low));
  }
  return (v - low) / (high - low);
}

std::vector<double> Axis::ticks() const {
  std::vector<double> out;
  if (kind == Kind::kCategories) return out;
  if (kind == Kind::kLog) {  // decades; 2 and 5 of each too over two decades or less
    const bool narrow = high / low <= 100.0 * 1.0001;
    for (double decade = low; decade <= high * 1.0001; decade *= 10.0)
      for (int m : {1, 2, 5})
        if ((m == 1 || narrow) && m * decade <= high * 1.0001) out.push_back(m * decade);
    return out;
  }
  const double step = nice_step(high - low, 5);
  for (double v = low; v <= high + 0.5 * step; v += step)
    out.push_back(std::fabs(v) < 1e-9 * step ? 0.0 : v);
  return out;
}

std::vector<double> Axis::minor_ticks() const {
  std::vector<double> out;
  if (kind != Kind::kLog) return out;
  const bool narrow = high / low <= 100.0 * 1.0001;  // 2 and 5 are ticks then (ticks())
  for (double decade = low; decade < high / 1.0001; decade *= 10.0)
    for (int m = 2; m <= 9; ++m)
      if ((narrow ? m != 2 && m != 5 : m == 2 || m == 5) && m * decade < high)
        out.push_back(m * decade);
  return out;
}

int Axis::exponent() const {
  if (kind != Kind::kLinear) return 0;
  const double largest = std::max(std::fabs(low), std::fabs(high));
  if (largest >= 1e4 || (largest > 0.0 && largest < 1e-2))
    return 3 * static_cast<int>(std::floor(std::log10(largest) / 3.0));
  return 0;
}

std::string Axis::label(double v) const {
  if (kind == Kind::kLog) return fmt::format("{:g}", v);
  return num(v / std::pow(10.0, exponent()));
}

std::pair<double, double> category_slot(std::size_t category, std::size_t index,
                                        std::size_t count) {
  const double slot = 0.8 / static_cast<double>(std::max<std::size_t>(1, count));
  return {static_cast<double>(category) + 0.1 + static_cast<double>(index) * slot, slot};
}

// --- Plots ------------------------------------------------------------------------------------

Plot::Plot(Svg& svg, Area area, Axis x, Axis y)
    : svg_(svg), area_(area), x_(std::move(x)), y_(std::move(y)) {}

double Plot::x(double v) const { return area_.left + x_.fraction(v) * (area_.right - area_.left); }
double Plot::y(double v) const {
  return area_.bottom + y_.fraction(v) * (area_.top - area_.bottom);
}

void Plot::draw_axes(const std::string& heading) {
  const Area& a = area_;
  for (double v : y_.minor_ticks()) svg_.line(a.left, y(v), a.right, y(v), kMinorGridStyle);
  for (double v : x_.minor_ticks()) svg_.line(x(v), a.bottom, x(v), a.top, kMinorGridStyle);
  for (double v : y_.ticks()) {
    svg_.line(a.left, y(v), a.right, y(v), kGridStyle);
    svg_.line(a.left - kTickPx, y(v), a.left, y(v), kAxisStyle);
    svg_.text(a.left - 7.0, y(v) - 4.0, y_.label(v), 11, R"(text-anchor="end")");
  }
  for (double v : x_.ticks()) {
    svg_.line(x(v), a.bottom, x(v), a.top, kGridStyle);
    svg_.line(x(v), a.bottom - kTickPx, x(v), a.bottom, kAxisStyle);
    svg_.text(x(v), a.bottom - 16.0, x_.label(v), 11, R"(text-anchor="middle")");
  }
  const std::size_t n = x_.categories.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double left = x(static_cast<double>(i));
    if (i > 0) svg_.line(left, a.bottom - 30.0, left, a.top, R"(stroke="#ddd" stroke-width="1")");
    svg_.text(x(static_cast<double>(i) + 0.5), a.bottom - 18.0, x_.categories[i], 12,
              R"(text-anchor="middle")");
  }
  svg_.line(a.left, a.bottom, a.left, a.top, kAxisStyle);
  svg_.line(a.left, a.bottom, a.right, a.bottom, kAxisStyle);
  const int e = y_.exponent();
  const std::string y_title = e == 0 ? y_.title : y_.title + " ×10" + superscript(e);
  const double mid = 0.5 * (a.bottom + a.top), title_x = a.left - 52.0;
  svg_.text(title_x, mid, y_title, 12, R"(text-anchor="middle" )" + upwards(svg_, title_x, mid));
  if (!x_.title.empty())
    svg_.text(0.5 * (a.left + a.right), a.bottom - 34.0, x_.title, 12, R"(text-anchor="middle")");
  if (!heading.empty()) svg_.text(a.left, a.top + 8.0, heading, 12, R"(font-weight="bold")");
}

void Plot::reference_y(double v, const std::string& label, const std::string& colour) {
  const std::string c = xml_escape(colour);
  svg_.line(area_.left, y(v), area_.right, y(v),
            R"(stroke=")" + c + R"(" stroke-width="1" stroke-dasharray="6 3")");
  svg_.text(area_.right, y(v) + 4.0, label, 10, R"(text-anchor="end" fill=")" + c + "\"");
}

void Plot::reference_x(double v, const std::string& label, const std::string& colour) {
  const std::string c = xml_escape(colour);
  svg_.line(x(v), area_.bottom, x(v), area_.top,
            R"(stroke=")" + c + R"(" stroke-width="1" stroke-dasharray="6 3")");
  svg_.text(x(v) - 4.0, area_.top - 12.0, label, 10, R"(text-anchor="end" fill=")" + c + "\"");
}

// --- Charts -----------------------------------------------------------------------------------

Chart::Chart(double width, double height, const std::string& title)
    : width_(width), height_(height), svg_(0.0, 0.0, width, height, static_cast<int>(width)) {
  svg_.text(16.0, height - 22.0, title, 15, "");
}

double Chart::legend(double x, double top, const std::vector<LegendEntry>& entries,
                     const std::vector<std::string>& notes) {
  double y = top;
  for (const LegendEntry& e : entries) {
    svg_.rect(x, y - 12.0, x + 12.0, y, "fill=\"" + xml_escape(e.colour) + "\"");
    svg_.text(x + 18.0, y - 11.0, e.label, 12, "");
    y -= 20.0;
  }
  for (const std::string& note : notes) {
    svg_.text(x, y - 10.0, note, 10, R"(fill="#666")");
    y -= 14.0;
  }
  return y;
}

void Chart::text(double x, double y, const std::string& content, int size_px,
                 const std::string& style) {
  svg_.text(x, y, content, size_px, style);
}

std::string upwards(const Svg& svg, double x, double y) {
  return fmt::format(R"svg(transform="rotate(-90 {:.2f} {:.2f})")svg", svg.px(x), svg.py(y));
}

void Chart::save(const std::string& file) const { write_text(file, svg_.str()); }

}  // namespace physplan::bench
