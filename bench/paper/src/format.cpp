// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/bench/format.hpp"

#include <unistd.h>  // gethostname

#include <algorithm>
#include <cctype>
#include <cmath>
#include <ctime>
#include <stdexcept>

#include <fmt/format.h>

#include "physplan/bench/output_files.hpp"
#include "physplan/svg.hpp"

namespace physplan::bench {

std::string num(double v) {
  if (!std::isfinite(v)) return kDash;
  const double a = std::fabs(v);
  if (a >= 100.0 && a < 1e5) return fmt::format("{:.0f}", v);
  return fmt::format("{:.3g}", v);
}

std::string interval(const metrics::Interval& ci) {
  return "[" + num(ci.low) + ", " + num(ci.high) + "]";
}

std::string percent(double share) {
  const double p = 100.0 * share;
  if (p == 0.0) return "0 %";
  if (p < 0.1) return fmt::format("{:.2g} %", p);
  return fmt::format("{:.1f} %", p);
}

std::string p_value(double p) { return p < 0.001 ? "< 0.001" : fmt::format("{:.3f}", p); }

std::string exact_number(double v) { return fmt::format("{}", v); }  // shortest round trip
std::string exact_number(const std::optional<double>& v) { return v ? exact_number(*v) : ""; }

std::string with_unit(const std::string& unit, const std::string& length_unit) {
  std::string out;
  for (char c : unit) out += c == 'L' ? length_unit : std::string(1, c);
  return out;
}

namespace {

// Code points, for padding columns that hold "—" or "²".
std::size_t display_width(const std::string& s) {
  return static_cast<std::size_t>(
      std::count_if(s.begin(), s.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

}  // namespace

std::string markdown(const Table& table) {
  const std::vector<std::string>& header = table.header;
  const std::string& align = table.align;
  std::vector<std::size_t> width(header.size(), 3);
  auto widen = [&](const std::vector<std::string>& row) {
    for (std::size_t i = 0; i < row.size() && i < width.size(); ++i)
      width[i] = std::max(width[i], display_width(row[i]));
  };
  widen(header);
  for (const auto& row : table.rows) widen(row);
  auto line = [&](const std::vector<std::string>& row) {
    std::string out = "|";
    for (std::size_t i = 0; i < width.size(); ++i) {
      const std::string cell = i < row.size() ? row[i] : "";
      const std::string pad(width[i] - display_width(cell), ' ');
      out += " " + (align[i] == 'r' ? pad + cell : cell + pad) + " |";
    }
    return out + "\n";
  };
  std::string out = line(header) + "|";
  for (std::size_t i = 0; i < width.size(); ++i)
    out +=
        (align[i] == 'r' ? std::string(width[i] + 1, '-') + ":" : std::string(width[i] + 2, '-')) +
        "|";
  out += "\n";
  for (const auto& row : table.rows) out += line(row);
  return out;
}

std::string html(const Table& table) {
  auto cell = [&](const char* tag, std::size_t i, const std::string& text) {
    const bool right = i < table.align.size() && table.align[i] == 'r';
    return fmt::format("<{}{}>{}</{}>", tag, right ? R"( class="r")" : "", xml_escape(text), tag);
  };
  std::string out = "<table>\n<thead><tr>";
  for (std::size_t i = 0; i < table.header.size(); ++i) out += cell("th", i, table.header[i]);
  out += "</tr></thead>\n<tbody>\n";
  for (const auto& row : table.rows) {
    out += "<tr>";
    for (std::size_t i = 0; i < row.size(); ++i) out += cell("td", i, row[i]);
    out += "</tr>\n";
  }
  return out + "</tbody>\n</table>\n";
}

std::string identifier(const std::string& name) {
  std::string out;
  for (char c : name) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) != 0;
    if (keep)
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (!out.empty() && out.back() != '_')
      out += '_';
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out.empty() ? "unnamed" : out;
}

std::string file_part(const std::string& name) {
  std::string out;
  for (char c : name)
    out += std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '-' || c == '_' || c == '.'
               ? c
               : '_';
  return out.empty() ? "unnamed" : out;
}

std::string url_path(const std::string& path) {
  std::string out;
  for (unsigned char c : path) {
    if (std::isalnum(c) != 0 || c == '-' || c == '_' || c == '.' || c == '/' || c == '~')
      out += static_cast<char>(c);
    else
      out += fmt::format("%{:02X}", c);
  }
  return out;
}

std::string now_text() {
  const std::time_t t = std::time(nullptr);
  std::tm local{};
  localtime_r(&t, &local);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%d %H:%M:%S", &local);
  return buffer;
}

std::string host_name() {
  char buffer[256] = {};
  if (gethostname(buffer, sizeof buffer - 1) != 0 || buffer[0] == '\0') return "unknown";
  return buffer;
}

void write_text(const std::string& file, const std::string& text) { write_file(file, text); }

}  // namespace physplan::bench
