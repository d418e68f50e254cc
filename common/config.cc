#include "common/config.h"

#include <fstream>
#include <sstream>

namespace uchile {

ConfigPath::ConfigPath(std::filesystem::path root, std::string_view robot,
                       std::string_view scenario) {
  if (!robot.empty() && !scenario.empty()) {
    folders_.push_back(root / "scenarios" / scenario / "robots" / robot);
    // One team's settings in a scenario (e.g. the baseline opponent): blue1..4, red1..4.
    for (const std::string_view team : {"blue", "red"}) {
      if (robot.starts_with(team)) folders_.push_back(root / "scenarios" / scenario / "teams" / std::string(team));
    }
  }
  if (!robot.empty()) folders_.push_back(root / "robots" / robot);
  if (!scenario.empty()) folders_.push_back(root / "scenarios" / scenario);
  folders_.push_back(root / "defaults");
}

std::optional<std::filesystem::path> ConfigPath::Find(std::string_view module) const {
  for (const auto& folder : folders_) {
    auto file = folder / (std::string(module) + ".yaml");
    if (std::filesystem::is_regular_file(file)) return file;
  }
  return std::nullopt;
}

ParamReader::ParamReader(YAML::Node node, std::string source, std::string path)
    : node_(std::move(node)), source_(std::move(source)), path_(std::move(path)) {}

namespace {

YAML::Node ParseDocument(std::string_view text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ": not valid YAML: " + e.msg + " (line " +
                      std::to_string(e.mark.line + 1) + ")");
  }
  if (root.IsNull()) return YAML::Node(YAML::NodeType::Map);  // an empty file keeps every default
  if (!root.IsMap()) throw ConfigError(source + ": expected a mapping of keys to values");
  return root;
}

}  // namespace

ParamReader ParamReader::FromFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw ConfigError(file.string() + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  return ParamReader(ParseDocument(text.str(), file.string()), file.string(), "");
}

ParamReader ParamReader::FromString(std::string_view yaml, std::string source) {
  YAML::Node node = ParseDocument(yaml, source);
  return ParamReader(std::move(node), std::move(source), "");
}

bool ParamReader::Has(std::string_view key) const {
  for (const auto& entry : node_) {
    if (entry.first.IsScalar() && entry.first.Scalar() == key) return true;
  }
  return false;
}

YAML::Node ParamReader::Get(std::string_view key) {
  read_.emplace(key);
  return node_[std::string(key)];
}

std::vector<std::string> ParamReader::Keys() const {
  std::vector<std::string> keys;
  for (const auto& entry : node_) keys.push_back(entry.first.Scalar());
  return keys;
}

ParamReader& ParamReader::Child(std::string_view key) {
  if (!Has(key)) throw ConfigError(Where(key) + ": required mapping is missing");
  YAML::Node child = Get(key);
  if (!child.IsMap()) throw ConfigError(Where(key) + ": expected a mapping of keys to values");
  std::string path = path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  return children_.emplace_back(ParamReader(child, source_, std::move(path)));
}

std::vector<ParamReader*> ParamReader::Items(std::string_view key) {
  if (!Has(key)) throw ConfigError(Where(key) + ": required list is missing");
  YAML::Node list = Get(key);
  if (!list.IsSequence()) throw ConfigError(Where(key) + ": expected a list");
  std::vector<ParamReader*> items;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = (path_.empty() ? "" : path_ + ".") + std::string(key) + "[" + std::to_string(i) + "]";
    if (!list[i].IsMap()) throw ConfigError(source_ + ": " + path + ": expected a mapping of keys to values");
    items.push_back(&children_.emplace_back(ParamReader(list[i], source_, path)));
  }
  return items;
}

void ParamReader::Finish() const {
  for (const auto& key : Keys()) {
    if (!read_.contains(key)) throw ConfigError(Where(key) + ": unknown key");
  }
  for (const auto& child : children_) child.Finish();
}

std::string ParamReader::Where(std::string_view key) const {
  return source_ + ": " + (path_.empty() ? "" : path_ + ".") + std::string(key);
}

}  // namespace uchile
