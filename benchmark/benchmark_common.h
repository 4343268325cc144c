// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// What the benchmarks print about the run: the machine, the date, the command.

#ifndef GCS_BENCHMARK_COMMON_H
#define GCS_BENCHMARK_COMMON_H

#include <cstddef>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>
#include <thread>

namespace gcs_benchmark {

/// A one-line description of this machine: its hardware threads and, on
/// Linux, the CPU model.
inline std::string machine_description()
{
  std::ostringstream out;
  out << std::thread::hardware_concurrency() << " hardware threads";
  std::ifstream cpuinfo("/proc/cpuinfo");
  for(std::string line; std::getline(cpuinfo, line);)
    if(line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos)
    {
      std::string model = line.substr(line.find(':') + 1);
      model.erase(0, model.find_first_not_of(' '));
      out << " (" << model << ")";
      break;
    }
  return out.str();
}

/// The current date and time, UTC.
inline std::string current_date()
{
  const std::time_t now = std::time(nullptr);
  std::ostringstream out;
  out << std::put_time(std::gmtime(&now), "%Y-%m-%d %H:%M:%S UTC");
  return out.str();
}

/// `value` with `digits` digits after the point.
inline std::string fixed(double value, int digits)
{
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

/// Text made safe for a Markdown table cell: on one line, '|' escaped.
inline std::string cell_text(const std::string& text)
{
  std::string cell;
  for(char c : text)
  {
    if(c == '|')
      cell += "\\|";
    else if(c == '\n' || c == '\r' || c == '\t')
      cell += ' ';
    else
      cell += c;
  }
  return cell;
}

/// The genus by the Euler characteristic `euler` = V - E + F = 2 - 2g, which
/// holds for a closed connected orientable surface only; otherwise why it
/// does not apply, as a table cell.
inline std::string genus_cell(bool closed, std::size_t components, long euler)
{
  const long two_g = 2 - euler;
  if(closed && components == 1 && two_g >= 0 && two_g % 2 == 0)
    return std::to_string(two_g / 2);
  std::ostringstream cell;
  cell << "n/a (";
  if(!closed)
    cell << "not closed, ";
  if(components != 1)
    cell << components << " components, ";
  cell << "χ = " << euler << ")";
  return cell.str();
}

/// `arg` as a POSIX shell would need it, so that a printed command can be rerun.
inline std::string shell_quoted(const std::string& arg)
{
  static const char* const safe = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-./=:+,@%";
  if(!arg.empty() && arg.find_first_not_of(safe) == std::string::npos)
    return arg;
  std::string quoted = "'";
  for(char c : arg)
    quoted += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

} // namespace gcs_benchmark

#endif
