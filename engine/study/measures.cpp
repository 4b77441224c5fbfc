#include "study/measures.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string_view>

namespace impact {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A value as the run writes it; from_chars is exact and locale-free, and
// reads "nan", "inf" and "-inf" too.
bool parse_value(std::string_view s, double& v) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && end == s.data() + s.size();
}

std::vector<std::string_view> fields(std::string_view line) {
  std::vector<std::string_view> out;
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    std::string_view f = line.substr(start, comma - start);
    while (!f.empty() && (f.front() == ' ' || f.front() == '\t')) f.remove_prefix(1);
    while (!f.empty() && (f.back() == ' ' || f.back() == '\t' || f.back() == '\r'))
      f.remove_suffix(1);
    out.push_back(f);
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

const std::vector<double>* last_row(const History& h) {
  return h.rows.empty() ? nullptr : &h.rows.back();
}

int column_of(const History& h, const std::string& name) {
  const int c = h.column(name);
  if (c < 0) throw std::runtime_error("history.csv has no column '" + name + "'");
  return c;
}

}  // namespace

int History::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

History read_history(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  History h;
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ":1: no header");
  for (std::string_view f : fields(line)) h.columns.emplace_back(f);
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty() || line == "\r") continue;
    const auto f = fields(line);
    if (f.size() != h.columns.size())
      throw std::runtime_error(path + ":" + std::to_string(n) + ": " + std::to_string(f.size()) +
                               " values, the header has " + std::to_string(h.columns.size()));
    std::vector<double>& row = h.rows.emplace_back(f.size());
    for (std::size_t i = 0; i < f.size(); ++i)
      if (!parse_value(f[i], row[i]))
        throw std::runtime_error(path + ":" + std::to_string(n) + ": " + h.columns[i] +
                                 ": not a number: '" + std::string(f[i]) + "'");
  }
  if (in.bad()) throw std::runtime_error(path + ": cannot read");
  return h;
}

double measure(const MetricDef& m, const History& h) {
  const int c = column_of(h, m.columns.front());
  const int t = m.measure == Measure::first_crossing || m.measure == Measure::duration_nonzero
                    ? column_of(h, "time")
                    : -1;
  const int b = m.measure == Measure::end_difference ? column_of(h, m.columns.at(1)) : -1;
  const std::vector<double>* end = last_row(h);
  if (end == nullptr) return kNaN;
  switch (m.measure) {
    case Measure::end:
      return (*end)[c];
    case Measure::end_difference:
      return (*end)[c] - (*end)[b];
    case Measure::max:
    case Measure::min:
    case Measure::max_abs:
    case Measure::max_below: {
      double best = m.measure == Measure::min ? std::numeric_limits<double>::infinity()
                                              : -std::numeric_limits<double>::infinity();
      for (const auto& row : h.rows) {
        const double y = m.measure == Measure::max_abs     ? std::abs(row[c])
                         : m.measure == Measure::max_below ? m.value - row[c]
                                                           : row[c];
        if (std::isnan(y)) return kNaN;
        best = m.measure == Measure::min ? std::min(best, y) : std::max(best, y);
      }
      return best;
    }
    case Measure::first_crossing: {
      const double v = m.value;
      if (h.rows.front()[c] == v) return h.rows.front()[t];
      for (std::size_t k = 1; k < h.rows.size(); ++k) {
        const double y0 = h.rows[k - 1][c], y1 = h.rows[k][c];
        const double t0 = h.rows[k - 1][t], t1 = h.rows[k][t];
        if (y1 == v) return t1;
        if ((y0 < v && y1 > v) || (y0 > v && y1 < v)) return t0 + (v - y0) * (t1 - t0) / (y1 - y0);
      }
      return kNaN;
    }
    case Measure::duration_nonzero: {
      double first = kNaN, last = kNaN;
      for (const auto& row : h.rows)
        if (row[c] != 0) {
          if (std::isnan(first)) first = row[t];
          last = row[t];
        }
      return std::isnan(first) ? 0.0 : last - first;
    }
  }
  return kNaN;
}

}  // namespace impact
