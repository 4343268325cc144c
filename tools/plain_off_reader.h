// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// A fast path for the commonest input of the tool: a plain ASCII OFF file.
// CGAL's reader parses with iostreams, which took 5.0 s of the 1.66M-vertex
// armadillo's end-to-end run (of 30 s allowed); std::from_chars on the whole
// file read at once takes a fraction of that. Only the plain form is taken:
// the header `OFF`, a line of three counts, vertices of exactly three
// finite coordinates, faces of a count of at least three and as many
// indices, `#` comments. Anything else (binary OFF, COFF, NOFF, colours, a
// '+' sign, a missing line) returns false, and the caller reads the file
// with CGAL as before, with CGAL's diagnostics.

#ifndef GRAPH_CONTRACTION_SKELETON_TOOLS_PLAIN_OFF_READER_H
#define GRAPH_CONTRACTION_SKELETON_TOOLS_PLAIN_OFF_READER_H

#include <charconv>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <string>
#include <vector>

namespace plain_off {

class Cursor
{
public:
  Cursor(const char* begin, const char* end) : p_(begin), end_(end) {}

  /// Skips blanks, line ends and comments; false at the end of the text.
  bool next_line_with_content()
  {
    for(;;)
    {
      skip_blanks();
      if(p_ == end_) return false;
      if(*p_ == '#') { skip_to_line_end(); continue; }
      if(*p_ == '\n' || *p_ == '\r') { ++p_; continue; }
      return true;
    }
  }

  /// True if only blanks or a comment remain on the current line (which
  /// is then consumed).
  bool at_line_end()
  {
    skip_blanks();
    if(p_ == end_) return true;
    if(*p_ == '#') { skip_to_line_end(); return true; }
    if(*p_ == '\n' || *p_ == '\r') { ++p_; return true; }
    return false;
  }

  bool word(const char* w)
  {
    skip_blanks();
    const char* q = p_;
    for(; *w; ++w, ++q)
      if(q == end_ || *q != *w) return false;
    if(q != end_ && !is_separator(*q)) return false;
    p_ = q;
    return true;
  }

  template <class Number>
  bool number(Number& x)
  {
    skip_blanks();
    const std::from_chars_result r = std::from_chars(p_, end_, x);
    if(r.ec != std::errc() || (r.ptr != end_ && !is_separator(*r.ptr))) return false;
    p_ = r.ptr;
    return true;
  }

private:
  static bool is_separator(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '#'; }
  void skip_blanks()
  {
    while(p_ != end_ && (*p_ == ' ' || *p_ == '\t')) ++p_;
  }
  void skip_to_line_end()
  {
    while(p_ != end_ && *p_ != '\n') ++p_;
  }

  const char* p_;
  const char* end_;
};

/// Reads `file` if it is a plain ASCII OFF file (see above) into `points`
/// (Point built from three doubles) and `polygons`; false otherwise, with
/// both left empty.
template <class Point>
bool read(const std::string& file, std::vector<Point>& points, std::vector<std::vector<std::size_t> >& polygons)
{
  points.clear();
  polygons.clear();
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if(!in) return false;
  const std::streamoff size = in.tellg();
  if(size <= 0) return false;
  std::string text(static_cast<std::size_t>(size), '\0');
  in.seekg(0);
  if(!in.read(&text[0], size)) return false;
  Cursor c(text.data(), text.data() + text.size());
  auto give_up = [&]() {
    points.clear();
    polygons.clear();
    return false;
  };
  std::size_t nv = 0, nf = 0, ne = 0;
  if(!c.next_line_with_content() || !c.word("OFF")) return give_up();
  if(!c.at_line_end() || !c.next_line_with_content()) return give_up();
  if(!c.number(nv) || !c.number(nf) || !c.number(ne) || !c.at_line_end()) return give_up();
  points.reserve(nv);
  for(std::size_t v = 0; v < nv; ++v)
  {
    double x, y, z;
    if(!c.next_line_with_content() || !c.number(x) || !c.number(y) || !c.number(z) || !c.at_line_end())
      return give_up();
    if(!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) return give_up();
    points.emplace_back(x, y, z);
  }
  polygons.resize(nf);
  for(std::size_t f = 0; f < nf; ++f)
  {
    std::size_t k = 0;
    if(!c.next_line_with_content() || !c.number(k) || k < 3) return give_up();
    polygons[f].resize(k);
    for(std::size_t& i : polygons[f])
      if(!c.number(i)) return give_up();
    if(!c.at_line_end()) return give_up();
  }
  return true;
}

} // namespace plain_off

#endif
