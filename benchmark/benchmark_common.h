// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// What the benchmarks print about the run: the machine, the date, the command.

#ifndef GCS_BENCHMARK_COMMON_H
#define GCS_BENCHMARK_COMMON_H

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
