// The .msh reader's cursor over ASCII tokens or binary values (read_gmsh.cpp).
// Private to mesh/.
#pragma once

#include "mesh/reader_support.hpp"

namespace impact::readers {

// Reads the fields of a .msh file, ASCII tokens or binary values, with the
// line (ASCII) or byte offset (binary) of the first bad one in the error.
class MshCursor {
 public:
  MshCursor(const std::string& data, const std::string& path, const SourceRef& where)
      : d_(data), path_(path), where_(where) {}

  bool binary = false;  // fields are binary (set inside the sections of a binary file)
  int size_bytes = 8;   // binary size_t

  [[noreturn]] void fail(const std::string& what) const {
    std::string at;
    if (binary) {
      at = path_ + " (byte " + std::to_string(pos_) + ")";
    } else {
      const auto line =
          std::count(d_.begin(), d_.begin() + static_cast<std::ptrdiff_t>(pos_), '\n');
      at = path_ + ":" + std::to_string(line + 1);
    }
    throw SceneError(where_, at + ": " + what);
  }

  [[noreturn]] void fail_end(const char* what) const {
    fail(std::string("unexpected end of file, expected ") + what + " (truncated file?)");
  }

  bool at_end() {
    skip_space();
    return pos_ >= d_.size();
  }

  // The next whitespace-separated token (ASCII parts of the file).
  std::string_view token(const char* what) {
    skip_space();
    if (pos_ >= d_.size()) fail_end(what);
    const std::size_t start = pos_;
    while (pos_ < d_.size() && !is_space(d_[pos_])) ++pos_;
    return std::string_view(d_).substr(start, pos_ - start);
  }

  // An `int` field (tags, dimensions, types).
  int integer(const char* what) {
    if (binary) return get<std::int32_t>(what);
    const std::int64_t v = ascii_integer(what);
    if (v < INT32_MIN || v > INT32_MAX) fail(std::string(what) + " out of range");
    return static_cast<int>(v);
  }

  // A `size_t` field (counts, node and element tags).
  std::int64_t size(const char* what) {
    std::int64_t v;
    if (binary) {
      if (size_bytes == 4) {
        v = get<std::uint32_t>(what);
      } else {
        const auto u = get<std::uint64_t>(what);
        if (u > static_cast<std::uint64_t>(INT64_MAX)) fail(std::string(what) + " out of range");
        v = static_cast<std::int64_t>(u);
      }
    } else {
      v = ascii_integer(what);
      if (v < 0) fail(std::string(what) + " must not be negative");
    }
    return v;
  }

  double real(const char* what) {
    double v;
    if (binary) {
      v = get<double>(what);
    } else {
      const std::string_view t = token(what);
      // from_chars takes no leading '+'
      const std::string_view n = !t.empty() && t.front() == '+' ? t.substr(1) : t;
      const auto r = std::from_chars(n.data(), n.data() + n.size(), v);
      if (r.ec != std::errc() || r.ptr != n.data() + n.size()) {
        pos_ -= t.size();
        fail(std::string("expected ") + what + " (a number), got '" + printable(t) + "'");
      }
    }
    if (!std::isfinite(v)) fail(std::string(what) + " is not finite");
    return v;
  }

  // A double-quoted name on the current line ($PhysicalNames).
  std::string quoted(const char* what) {
    skip_space();
    if (pos_ >= d_.size()) fail_end(what);
    if (d_[pos_] != '"') fail(std::string("expected ") + what + " in double quotes");
    const std::size_t close = d_.find_first_of("\"\n", pos_ + 1);
    if (close == std::string::npos || d_[close] != '"')
      fail(std::string(what) + " has no closing quote");
    std::string s = d_.substr(pos_ + 1, close - pos_ - 1);
    pos_ = close + 1;
    return s;
  }

  // After a section's name: its binary data starts after exactly one line end
  // (skipping blanks there could eat data bytes 0x09, 0x0a, 0x0d, 0x20).
  void start_binary_data() {
    if (pos_ < d_.size() && d_[pos_] == '\r') ++pos_;
    if (pos_ >= d_.size()) fail_end("the section's data");
    if (d_[pos_] != '\n') fail("expected a line end after the section name");
    ++pos_;
    binary = true;
  }

  void expect_end(const std::string& section) {
    binary = false;
    const std::string end = "$End" + section;
    skip_space();
    if (d_.compare(pos_, end.size(), end) != 0) {
      const std::string_view got = token(end.c_str());
      fail("expected " + end + ", got '" + printable(got) + "' (wrong counts in $" + section +
           ", or a truncated file?)");
    }
    pos_ += end.size();
  }

  void skip_section(const std::string& section) {
    const std::string end = "$End" + section;
    const std::size_t at = d_.find(end, pos_);
    if (at == std::string::npos)
      fail("section $" + section + " has no " + end + " (truncated file?)");
    pos_ = at + end.size();
  }

  // `count` items of at least `ascii_bytes` / `binary_bytes` each must fit in
  // what is left of the file: a corrupt count fails here, before any allocation.
  void check_count(std::int64_t count, std::int64_t ascii_bytes, std::int64_t binary_bytes,
                   const char* what) const {
    const auto left = static_cast<std::int64_t>(d_.size() - std::min(pos_, d_.size()));
    const std::int64_t each = binary ? binary_bytes : ascii_bytes;
    if (count > left / std::max<std::int64_t>(each, 1))
      fail(std::to_string(count) + " " + what +
           " cannot fit in the rest of the file (truncated file?)");
  }

  // A token for a message: at most 40 characters, bytes that are not
  // printable ASCII (binary data read as text) shown as '?'.
  static std::string printable(std::string_view t) {
    std::string s(t.substr(0, 40));
    for (char& ch : s)
      if (!std::isprint(static_cast<unsigned char>(ch))) ch = '?';
    return s;
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
  void skip_space() {
    while (pos_ < d_.size() && is_space(d_[pos_])) ++pos_;
  }

  std::int64_t ascii_integer(const char* what) {
    const std::string_view t = token(what);
    std::int64_t v = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size()) {
      pos_ -= t.size();
      fail(std::string("expected ") + what + " (an integer), got '" + printable(t) + "'");
    }
    return v;
  }

  template <class T>
  T get(const char* what) {
    if (d_.size() - std::min(pos_, d_.size()) < sizeof(T)) fail_end(what);
    T v;
    std::memcpy(&v, d_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }

  const std::string& d_;
  const std::string& path_;
  const SourceRef& where_;
  std::size_t pos_ = 0;
};

}  // namespace impact::readers
