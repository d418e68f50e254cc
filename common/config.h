#pragma once
// Parameters from YAML files in config/, looked up along a layered path.
//
// Lookup: for module M the file M.yaml is searched in config/robots/<robot>/,
// then config/scenarios/<scenario>/, then config/defaults/; the first file found
// is used whole (no merging, so one file tells the whole story). A module with
// no file keeps the defaults of its Params struct.
//
// Reading is strict: a key the module does not know, or a value of the wrong
// type, is a ConfigError whose message names the file and the key path.
//
// A Params struct joins in by providing, in its namespace,
//   void ReadParams(uchile::ParamReader& reader, Params* params);
// which calls reader.Read("key", &params->field) for each field.

#include <cstdint>
#include <filesystem>
#include <list>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace uchile {

/// Bad set-up input: a config, model or command-line value. The message names
/// the file (or option) and the field, and says what was expected.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The folders searched for module parameter files, most specific first:
/// scenarios/<scenario>/robots/<robot>/, scenarios/<scenario>/teams/<blue|red>/, robots/<robot>/,
/// scenarios/<scenario>/, defaults/.
class ConfigPath {
 public:
  /// `root` is the config/ folder; an empty `robot` or `scenario` skips that layer.
  ConfigPath(std::filesystem::path root, std::string_view robot, std::string_view scenario);

  const std::vector<std::filesystem::path>& folders() const { return folders_; }
  /// The first `<module>.yaml` along the path, or nullopt (built-in defaults).
  std::optional<std::filesystem::path> Find(std::string_view module) const;

 private:
  std::vector<std::filesystem::path> folders_;
};

/// Strict reader of one YAML mapping. Keys are optional unless read with Require.
class ParamReader {
 public:
  /// Parses `file`; throws ConfigError naming the file (and line) on bad YAML
  /// or when the document is not a mapping.
  static ParamReader FromFile(const std::filesystem::path& file);
  /// Parses inline YAML; `source` names it in error messages.
  static ParamReader FromString(std::string_view yaml, std::string source);

  /// Reads `key` into `value` if present; otherwise leaves the default.
  template <typename T>
  void Read(std::string_view key, T* value);
  /// Reads `key` into `value`; throws if it is missing.
  template <typename T>
  void Require(std::string_view key, T* value);
  /// The nested mapping at `key` (which must exist and be a mapping). Its keys
  /// are checked by this reader's Finish().
  ParamReader& Child(std::string_view key);
  /// The mappings of the list at `key` (which must exist and be a list of
  /// mappings), as readers whose keys this reader's Finish() checks; their
  /// messages name them "key[i]".
  std::vector<ParamReader*> Items(std::string_view key);

  bool Has(std::string_view key) const;
  /// Keys of the mapping in file order.
  std::vector<std::string> Keys() const;
  /// Throws ConfigError for the first key (here or in a child) that was never read.
  void Finish() const;

  /// "file.yaml: key.path" for messages.
  std::string Where(std::string_view key) const;
  const std::string& source() const { return source_; }

 private:
  ParamReader(YAML::Node node, std::string source, std::string path);
  YAML::Node Get(std::string_view key);
  template <typename T>
  void Convert(std::string_view key, const YAML::Node& node, T* value) const;

  YAML::Node node_;
  std::string source_;
  std::string path_;  // key path of this mapping inside the file, "" at the top
  std::set<std::string, std::less<>> read_;
  std::list<ParamReader> children_;
};

/// Where one module's parameters came from, for the start-up log.
struct ParamOrigin {
  std::string module;
  std::string source;  // file path, or "built-in defaults"
};

/// Loads module parameters along `path`, recording the origin in `origins`.
template <typename Params>
Params LoadParams(const ConfigPath& path, std::string_view module,
                  std::vector<ParamOrigin>* origins) {
  Params params{};
  const auto file = path.Find(module);
  if (file) {
    ParamReader reader = ParamReader::FromFile(*file);
    ReadParams(reader, &params);
    reader.Finish();
  }
  if (origins) {
    origins->push_back({std::string(module), file ? file->string() : "built-in defaults"});
  }
  return params;
}

// ---- implementation of the templates ----

template <typename T>
void ParamReader::Convert(std::string_view key, const YAML::Node& node, T* value) const {
  try {
    if constexpr (std::is_same_v<T, std::string>) {
      if (!node.IsScalar()) throw YAML::BadConversion(node.Mark());
      *value = node.Scalar();
    } else if constexpr (std::is_arithmetic_v<T>) {
      if (!node.IsScalar()) throw YAML::BadConversion(node.Mark());
      *value = node.as<T>();
    } else {
      // Sequences: std::vector<U> of scalars.
      if (!node.IsSequence()) throw YAML::BadConversion(node.Mark());
      T out;
      out.reserve(node.size());
      for (std::size_t i = 0; i < node.size(); ++i) {
        typename T::value_type element{};
        Convert(std::string(key) + "[" + std::to_string(i) + "]", node[i], &element);
        out.push_back(element);
      }
      *value = std::move(out);
    }
  } catch (const YAML::BadConversion&) {
    const char* expected = std::is_same_v<T, bool>              ? "true or false"
                           : std::is_same_v<T, std::string>     ? "a string"
                           : std::is_integral_v<T>              ? "an integer"
                           : std::is_floating_point_v<T>        ? "a number"
                                                                : "a list";
    std::string got = node.IsScalar() ? "'" + node.Scalar() + "'"
                      : node.IsSequence() ? "a list"
                      : node.IsMap()      ? "a mapping"
                                          : "nothing";
    throw ConfigError(Where(key) + ": expected " + expected + ", got " + got + " (line " +
                      std::to_string(node.Mark().line + 1) + ")");
  }
}

template <typename T>
void ParamReader::Read(std::string_view key, T* value) {
  if (!Has(key)) {
    read_.emplace(key);
    return;
  }
  Convert(key, Get(key), value);
}

template <typename T>
void ParamReader::Require(std::string_view key, T* value) {
  if (!Has(key)) throw ConfigError(Where(key) + ": required key is missing");
  Convert(key, Get(key), value);
}

}  // namespace uchile
