// Reading a YAML tree so that every error names the file, the line and the
// dotted key ("FILE:LINE: KEY: what is wrong", SCENE.md), and applying the
// --set overrides to the tree. Internal to impact_scene and to the study
// file's reader (study/load_study.cpp, which reads another YAML file with
// the same messages): yaml-cpp stays behind scene_loader.hpp otherwise.
//
// Lines: yaml-cpp marks are 0-based; everything here is 1-based. A map's
// value is located at its key's line (an empty value is marked on the next
// line by yaml-cpp, and "mesh:" is where a reader looks for the mesh); a
// scalar at its own line; a list item at the item.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scene/scene_def.hpp"

namespace impact::yaml {

using Names = std::vector<std::string_view>;

// "a, b, c"
std::string join(const Names& names);
std::string join(const std::vector<std::string>& names);

// " (did you mean 'x'?)" when one of `known` is a plausible typo of `word`, else "".
std::string did_you_mean(std::string_view word, const Names& known);

// Throws SceneError ("FILE:LINE: ...") unless `text` (a `noun` file: scene,
// study) is one YAML document, all of it read (yaml_reader.cpp says why not
// YAML::LoadAll: yaml-cpp 0.7 loops on a ',' outside [ ] or { }).
void check_one_document(const std::string& path, const std::string& text, std::string_view noun);

// The accepted range of a physical quantity (scene/ranges.hpp): [lo, hi],
// or (lo, hi] when lo_open; `unit` and `what` (why these bounds) go into the
// message of a value outside it.
struct Range {
  double lo, hi;
  const char* unit;
  const char* what;
  bool lo_open = false;
  bool contains(double v) const { return (lo_open ? v > lo : v >= lo) && v <= hi; }
  // "[0.001, 1e+08] kg/m^3 (WHAT)"
  std::string text() const;
};

// A subtree that a --set replaced or created: errors at or under `path` name
// the override ("--set KEY: ..."), not a line of the file.
struct SetOrigin {
  std::string path;     // normalised dotted path ("bodies.0.name")
  std::string set_key;  // the KEY as the user typed it
};

// Applies "KEY=VALUE" overrides to `root` (a map) in order. KEY is a dotted
// path, list items by index; VALUE is read as YAML ("0.3", "[1, 0, 0]",
// "{model: none}"). A missing map key is created, along with missing maps on
// the way (validation then rejects it if it is unknown); a missing list item
// or a path through a scalar is an error "--set KEY: ...".
std::vector<SetOrigin> apply_overrides(YAML::Node root, const std::vector<std::string>& overrides);

// The scene file and the overrides: turns (path, line) into a SourceRef.
class Source {
 public:
  Source(std::string file, std::vector<SetOrigin> origins);
  SourceRef ref(const std::string& path, int line) const;

 private:
  std::string file_;
  std::vector<SetOrigin> origins_;
};

// One node of the tree with its dotted path and line; the typed accessors
// throw SceneError ("expected a number, got 'abc'") naming both.
class Value {
 public:
  Value(const Source& source, YAML::Node node, std::string path, int line);

  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }
  int line() const { return line_; }
  SourceRef where() const { return source_->ref(path_, line_); }
  [[noreturn]] void fail(const std::string& what) const;

  // The value of `key` in this map, located at `line` (the key's line).
  Value child(std::string_view key, const YAML::Node& node, int line) const;
  // Where `key` of this map would be: its path at this value's line, for
  // "missing required key" and for the defaults of absent keys.
  SourceRef where_of_child(std::string_view key) const;
  // The same value located at another line (a key's, for errors about keys).
  Value at_line(int line) const { return Value(*source_, node_, path_, line); }

  bool is_null() const { return node_.IsNull(); }
  bool is_scalar() const { return node_.IsScalar(); }
  bool is_list() const { return node_.IsSequence(); }
  bool is_map() const { return node_.IsMap(); }
  // How the value reads in a message: 'abc', a map, a list of 2, nothing.
  std::string shown() const;
  // The scalar's text as written ("" for a non-scalar), for messages.
  const std::string& scalar() const;

  std::string text() const;  // any scalar
  double number() const;     // finite
  double positive() const;   // > 0
  double non_negative() const;
  // A number in `range`; outside it "must be in [lo, hi] UNIT (WHAT), got X".
  double in(const Range& range) const;
  int integer(int min) const;  // a whole number >= min
  bool boolean() const;        // true | false
  // One of `known`; one of `later` is "not implemented yet". `noun` names
  // the thing in messages: "unknown model 'elastc' (did you mean 'elastic'?)".
  std::string choice(std::string_view noun, const Names& known, const Names& later = {}) const;
  // A list's items (an empty value is an empty list).
  std::vector<Value> items() const;
  // A list of min..max numbers.
  std::vector<double> numbers(std::size_t min, std::size_t max) const;

 private:
  void refuse_quoted(const char* what) const;

  const Source* source_;
  YAML::Node node_;
  std::string path_;
  int line_;
};

// A map whose keys were checked on construction: not a map, an unknown key
// (with a suggestion), a duplicate key or a non-scalar key are errors. An
// empty value reads as an empty map. `context` ("for generate: box") is
// added to the unknown- and missing-key messages.
class Map {
 public:
  Map(const Value& value, Names known, std::string context = {});
  static Map any(const Value& value);  // any keys: a map of names

  const Value& value() const { return value_; }
  SourceRef where() const { return value_.where(); }
  // Where a key that may be absent is (its own place, or this map's line).
  SourceRef where_of(std::string_view key) const;
  [[noreturn]] void fail(const std::string& what) const { value_.fail(what); }

  bool has(std::string_view key) const { return find(key).has_value(); }
  std::optional<Value> find(std::string_view key) const;
  Value get(std::string_view key) const;  // required: "missing required key" at this map's line

  struct Entry {
    std::string key;
    Value value;
  };
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  Map(const Value& value, Names known, std::string context, bool any_key);

  Value value_;
  std::string context_;
  std::vector<Entry> entries_;
};

}  // namespace impact::yaml
