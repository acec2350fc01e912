// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// How the report writes numbers, tables and files: shared by every output of the report.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "physplan/metrics/summary.hpp"

namespace physplan::bench {

inline constexpr const char* kDash = "—";  ///< no value

/// Three significant digits ("0.0293", "4.55", "14877", "8.09e+05"): whole numbers from 100 to
/// 99 999, exponents only beyond; "—" for NaN and infinities.
std::string num(double v);
std::string interval(const metrics::Interval& ci);  ///< "[0.1, 0.2]"
std::string percent(double share);                  ///< 0.031 -> "3.1 %"
std::string p_value(double p);                      ///< "< 0.001" or "0.029"
/// The shortest text that reads back as the same double ("0.1", "12.5"); empty when absent.
///@{
std::string exact_number(double v);
std::string exact_number(const std::optional<double>& v);
///@}
/// A metric's unit with "L" replaced by the scenes' length unit: "N s L" -> "N s mm".
std::string with_unit(const std::string& unit, const std::string& length_unit);

/// A table of text cells, written as Markdown (padded, readable in a terminal) or as HTML.
struct Table {
  std::vector<std::string> header;             ///< one name per column
  std::vector<std::vector<std::string>> rows;  ///< each as many cells as the header
  std::string align;                           ///< one 'l' or 'r' per column
};
/// The table in Markdown, its columns padded to their widest cell.
std::string markdown(const Table& table);
std::string html(const Table& table);  ///< every cell escaped

/// Lower-case letters, digits and '_' only: a name SQLite takes as a column.
std::string identifier(const std::string& name);
/// A name made safe as part of a file name: letters, digits, '-', '_' and '.' kept, others '_'.
std::string file_part(const std::string& name);
/// A relative path made safe inside an HTML attribute (percent-encoded where needed).
std::string url_path(const std::string& path);

std::string now_text();   ///< "YYYY-MM-DD HH:MM:SS", local time
std::string host_name();  ///< this machine's name, or "unknown"

/// Writes `text` to `file`, every write checked (output_files.hpp's write_file); throws
/// std::runtime_error naming the file and the reason if it cannot be written.
void write_text(const std::string& file, const std::string& text);

}  // namespace physplan::bench
