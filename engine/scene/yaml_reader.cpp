#include "scene/yaml_reader.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>
#include <system_error>
#include <utility>

namespace impact::yaml {
namespace {

std::string dotted(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

// 1-based line of a node, or `fallback` when yaml-cpp has no mark (a node
// built by an override rather than parsed).
int line_of(const YAML::Node& node, int fallback) {
  const int line = node.Mark().line;
  return line >= 0 ? line + 1 : fallback;
}

// Levenshtein distance, for the "did you mean" of a misspelt key or value.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool parse_double(std::string_view s, double& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  // from_chars: exact, and independent of the C locale (strtod is not).
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size();
}

bool parse_integer(std::string_view s, long long& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size();
}

bool parse_index(std::string_view s, std::size_t& out) {
  if (s.empty() || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size();
}

bool has_key(const YAML::Node& map, const std::string& key) {
  if (!map.IsMap()) return false;
  for (auto it = map.begin(); it != map.end(); ++it)
    if (it->first.IsScalar() && it->first.Scalar() == key) return true;
  return false;
}

std::string trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return std::string(s.substr(first, s.find_last_not_of(" \t") - first + 1));
}

// Records where a document's first node starts and whether it is null.
class FirstNode : public YAML::EventHandler {
 public:
  bool seen = false, null = false;
  YAML::Mark mark;
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { note(m, true); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { note(m, false); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                const std::string&) override {
    note(m, false);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    note(m, false);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    note(m, false);
  }
  void OnMapEnd() override {}

 private:
  void note(const YAML::Mark& m, bool is_null) {
    if (seen) return;
    seen = true;
    null = is_null;
    mark = m;
  }
};

}  // namespace

// A scene (or study) file is one YAML document, and all of it is read. Not
// with YAML::LoadAll: yaml-cpp 0.7's parser stops at a token it cannot take (a
// ',' outside [ ] or { }), YAML::Load returns the document before it with
// the rest dropped, and LoadAll then loops forever, allocating, on empty
// documents at that token (yaml-cpp issue #1040, fixed upstream by pull
// request #1319, after Debian 12's 0.7; found by tests/fuzz/fuzz_scene). So
// the parser is asked for at most two documents after the first: none is
// one document; a stuck parser returns the same empty document again.
void check_one_document(const std::string& path, const std::string& text, std::string_view noun) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  FirstNode first;
  if (!parser.HandleNextDocument(first)) return;
  FirstNode second;
  if (!parser.HandleNextDocument(second)) return;
  FirstNode third;
  const bool stuck = second.null && parser.HandleNextDocument(third) && third.null &&
                     third.mark.pos == second.mark.pos;
  throw SceneError(SourceRef{path, second.mark.line + 1, ""},
                   stuck ? std::string("YAML syntax error: unexpected text here (a ',' outside [ ] or { }?)")
                         : "a " + std::string(noun) +
                               " file holds one YAML document; a second one starts here");
}

std::string join(const Names& names) {
  std::string s;
  for (std::string_view n : names) s += (s.empty() ? "" : ", ") + std::string(n);
  return s;
}

std::string join(const std::vector<std::string>& names) {
  return join(Names(names.begin(), names.end()));
}

std::string did_you_mean(std::string_view word, const Names& known) {
  std::string_view best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (std::string_view k : known) {
    // A case slip ("3D") always counts; otherwise at most one edit per three
    // letters, so that "poison" finds "poisson" but "2d" does not find "3d".
    const std::size_t d = lower(word) == lower(k) ? 0 : edit_distance(word, k);
    if (d < best_distance) best_distance = d, best = k;
  }
  if (best.empty() || 3 * best_distance > word.size()) return "";
  return " (did you mean '" + std::string(best) + "'?)";
}

std::string Range::text() const {
  std::ostringstream s;
  s << (lo_open ? "(" : "[") << lo << ", " << hi << "]" << (*unit ? " " : "") << unit;
  if (*what) s << " (" << what << ")";
  return s.str();
}

// ---------------------------------------------------------------- overrides

std::vector<SetOrigin> apply_overrides(YAML::Node root, const std::vector<std::string>& overrides) {
  std::vector<SetOrigin> origins;
  for (const std::string& arg : overrides) {
    const std::size_t eq = arg.find('=');
    const std::string key = trim(std::string_view(arg).substr(0, eq));
    if (eq == std::string::npos || key.empty())
      throw SceneError("--set " + arg + ": expected KEY=VALUE, e.g. --set time_step.cfl=0.5");
    const auto fail = [&key](const std::string& what) {
      throw SceneError("--set " + key + ": " + what);
    };

    std::vector<std::string> parts;
    for (std::size_t start = 0;;) {
      const std::size_t dot = key.find('.', start);
      parts.push_back(key.substr(start, dot - start));
      if (parts.back().empty()) fail("empty part in the dotted key");
      if (dot == std::string::npos) break;
      start = dot + 1;
    }

    const std::string text = arg.substr(eq + 1);
    YAML::Node value;
    try {
      value = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      fail("cannot read '" + text + "' as a YAML value: " + e.msg);
    }

    // Walk with a handle (reset() rebinds it; assigning a Node would
    // overwrite the node it refers to, which is how the value is set).
    YAML::Node cur = root;
    std::string path, created;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const bool last = i + 1 == parts.size();
      const std::string& part = parts[i];
      const std::string here = path.empty() ? "the scene" : path;
      if (cur.IsSequence()) {
        std::size_t index = 0;
        if (!parse_index(part, index))
          fail(here + " is a list; expected an item index, got '" + part + "'");
        if (index >= cur.size())
          fail("no such item (" + here + " has " + std::to_string(cur.size()) + ")");
        path = dotted(path, std::to_string(index));
        if (last) {
          cur[index] = value;
        } else {
          cur.reset(cur[index]);
        }
      } else if (cur.IsMap() || cur.IsNull()) {
        path = dotted(path, part);
        if (last) {
          cur[part] = value;
        } else {
          if (!has_key(cur, part)) {
            cur[part] = YAML::Node(YAML::NodeType::Map);
            if (created.empty()) created = path;
          }
          cur.reset(cur[part]);
        }
      } else {
        fail(here + " is a value ('" + cur.Scalar() + "'), not a map or a list");
      }
    }
    origins.push_back({created.empty() ? path : created, key});
  }
  return origins;
}

// ------------------------------------------------------------------- Source

Source::Source(std::string file, std::vector<SetOrigin> origins)
    : file_(std::move(file)), origins_(std::move(origins)) {}

SourceRef Source::ref(const std::string& path, int line) const {
  // The last override that wrote this path (or a map above it) wins.
  for (auto it = origins_.rbegin(); it != origins_.rend(); ++it) {
    const std::string& p = it->path;
    if (path == p ||
        (path.size() > p.size() && path.compare(0, p.size(), p) == 0 && path[p.size()] == '.'))
      return SourceRef{file_, 0, path, it->set_key};
  }
  return SourceRef{file_, line, path};
}

// -------------------------------------------------------------------- Value

Value::Value(const Source& source, YAML::Node node, std::string path, int line)
    : source_(&source), node_(std::move(node)), path_(std::move(path)), line_(line) {}

void Value::fail(const std::string& what) const { throw SceneError(where(), what); }

Value Value::child(std::string_view key, const YAML::Node& node, int line) const {
  return Value(*source_, node, dotted(path_, key), line);
}

SourceRef Value::where_of_child(std::string_view key) const {
  return source_->ref(dotted(path_, key), line_);
}

std::string Value::shown() const {
  if (is_null()) return "nothing";
  if (is_map()) return "a map";
  if (is_list()) return "a list of " + std::to_string(node_.size());
  return "'" + node_.Scalar() + "'";
}

const std::string& Value::scalar() const {
  static const std::string none;
  return is_scalar() ? node_.Scalar() : none;
}

std::string Value::text() const {
  if (!is_scalar()) fail("expected a name or text, got " + shown());
  return node_.Scalar();
}

// A quoted scalar ("5e-6", 'true') is text in YAML (tag "!"): a number or
// a boolean written so is refused, not read as one (README "Additions").
void Value::refuse_quoted(const char* what) const {
  if (is_scalar() && node_.Tag() == "!")
    fail(std::string("expected ") + what + ", got the quoted text " + shown() +
         " (write it without quotes)");
}

double Value::number() const {
  refuse_quoted("a number");
  double v = 0;
  if (!is_scalar() || !parse_double(node_.Scalar(), v)) fail("expected a number, got " + shown());
  if (!std::isfinite(v)) fail("expected a finite number, got " + shown());
  return v;
}

double Value::positive() const {
  const double v = number();
  if (!(v > 0)) fail("must be > 0, got " + scalar());
  return v;
}

double Value::non_negative() const {
  const double v = number();
  if (!(v >= 0)) fail("must be >= 0, got " + scalar());
  return v;
}

double Value::in(const Range& range) const {
  const double v = number();
  if (!range.contains(v)) fail("must be in " + range.text() + ", got " + scalar());
  return v;
}

int Value::integer(int min) const {
  refuse_quoted("a whole number");
  long long v = 0;
  if (!is_scalar() || !parse_integer(node_.Scalar(), v))
    fail("expected a whole number, got " + shown());
  if (v < min) fail("must be >= " + std::to_string(min) + ", got " + scalar());
  if (v > std::numeric_limits<int>::max()) fail("too large, got " + scalar());
  return static_cast<int>(v);
}

bool Value::boolean() const {
  refuse_quoted("true or false");
  const std::string s = is_scalar() ? lower(node_.Scalar()) : std::string();
  if (s == "true") return true;
  if (s == "false") return false;
  fail("expected true or false, got " + shown());
}

std::string Value::choice(std::string_view noun, const Names& known, const Names& later) const {
  if (!is_scalar()) fail("expected a " + std::string(noun) + " name, got " + shown());
  const std::string& s = node_.Scalar();
  if (std::find(known.begin(), known.end(), s) != known.end()) return s;
  if (std::find(later.begin(), later.end(), s) != later.end())
    fail(std::string(noun) + " '" + s + "' is not implemented yet (implemented: " + join(known) +
         ")");
  Names all = known;
  all.insert(all.end(), later.begin(), later.end());
  const std::string hint = did_you_mean(s, all);
  fail("unknown " + std::string(noun) + " '" + s + "'" +
       (hint.empty() ? " (expected one of: " + join(all) + ")" : hint));
}

std::vector<Value> Value::items() const {
  std::vector<Value> out;
  if (is_null()) return out;
  if (!is_list()) fail("expected a list, got " + shown());
  std::size_t i = 0;
  for (auto it = node_.begin(); it != node_.end(); ++it, ++i)
    out.emplace_back(*source_, *it, dotted(path_, std::to_string(i)), line_of(*it, line_));
  return out;
}

std::vector<double> Value::numbers(std::size_t min, std::size_t max) const {
  if (!is_list() || node_.size() < min || node_.size() > max) {
    const std::string count = min == max       ? std::to_string(min)
                              : max == min + 1 ? std::to_string(min) + " or " + std::to_string(max)
                                               : std::to_string(min) + " to " + std::to_string(max);
    fail("expected a list of " + count + " numbers, got " + shown());
  }
  std::vector<double> out;
  for (const Value& item : items()) out.push_back(item.number());
  return out;
}

// ---------------------------------------------------------------------- Map

Map::Map(const Value& value, Names known, std::string context)
    : Map(value, std::move(known), std::move(context), false) {}

Map Map::any(const Value& value) { return Map(value, {}, {}, true); }

Map::Map(const Value& value, Names known, std::string context, bool any_key)
    : value_(value), context_(std::move(context)) {
  if (value.is_null()) return;
  if (!value.is_map()) value.fail("expected a map, got " + value.shown());
  const std::string suffix = context_.empty() ? "" : " " + context_;
  const YAML::Node& node = value.node();
  for (auto it = node.begin(); it != node.end(); ++it) {
    // Copies: the iterator's pair is a temporary, its nodes are handles.
    const YAML::Node k = it->first;
    const YAML::Node v = it->second;
    const int key_line = line_of(k, value.line());
    if (!k.IsScalar())
      value.at_line(key_line).fail(std::string("expected a key name, got ") +
                                   (k.IsNull() ? "an empty key" : "a map or a list as a key"));
    const std::string& name = k.Scalar();
    // A scalar is where it is written; a map, a list or an empty value
    // where its key is (see the header).
    const int line = v.IsScalar() ? line_of(v, key_line) : key_line;
    const Value child = value.child(name, v, line);
    for (const Entry& e : entries_)
      if (e.key == name)
        value.child(name, k, key_line)
            .fail("duplicate key (first at line " + std::to_string(e.value.line()) + ")");
    if (!any_key && std::find(known.begin(), known.end(), name) == known.end()) {
      const std::string hint = did_you_mean(name, known);
      value.child(name, k, key_line)
          .fail("unknown key" + suffix +
                (hint.empty() ? " (expected one of: " + join(known) + ")" : hint));
    }
    entries_.push_back({name, child});
  }
}

SourceRef Map::where_of(std::string_view key) const {
  if (auto v = find(key)) return v->where();
  return value_.where_of_child(key);
}

std::optional<Value> Map::find(std::string_view key) const {
  for (const Entry& e : entries_)
    if (e.key == key) return e.value;
  return std::nullopt;
}

Value Map::get(std::string_view key) const {
  if (auto v = find(key)) return *v;
  throw SceneError(value_.where_of_child(key),
                   "missing required key" + (context_.empty() ? "" : " " + context_));
}

}  // namespace impact::yaml
