#include "perception/colour_table.h"

#include <charconv>
#include <fstream>
#include <sstream>

#include "common/config.h"

namespace uchile::perception {

namespace {

// Reads the file line by line, skipping comments and blank lines; every error
// names the source and the line.
class LineReader {
 public:
  LineReader(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  // The next meaningful line split into words; throws at the end of the text.
  std::vector<std::string_view> Next(std::string_view expecting) {
    while (pos_ < text_.size()) {
      const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
      std::string_view line = text_.substr(pos_, end - pos_);
      pos_ = end + 1;
      ++line_number_;
      if (const auto hash = line.find('#'); hash != std::string_view::npos) {
        line = line.substr(0, hash);
      }
      std::vector<std::string_view> words;
      std::size_t i = 0;
      while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
        std::size_t j = i;
        while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
        if (j > i) words.push_back(line.substr(i, j - i));
        i = j;
      }
      if (!words.empty()) return words;
    }
    throw Error(std::string(expecting), "the file ends early (truncated?)");
  }

  ConfigError Error(const std::string& field, const std::string& what) const {
    return ConfigError(source_ + ": line " + std::to_string(line_number_) + ": " + field + ": " +
                       what);
  }

  long Integer(std::string_view word, const std::string& field) const {
    long value = 0;
    const auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (ec != std::errc() || ptr != word.data() + word.size()) {
      throw Error(field, "expected an integer, got '" + std::string(word) + "'");
    }
    return value;
  }

  // The next line, which must be `keyword` followed by `values` words.
  std::vector<std::string_view> Expect(std::string_view keyword, std::size_t values) {
    auto words = Next(keyword);
    if (words[0] != keyword || words.size() != values + 1) {
      throw Error(std::string(keyword), "expected '" + std::string(keyword) + "' and " +
                                            std::to_string(values) + " value(s)");
    }
    return words;
  }

 private:
  std::string_view text_;
  const std::string& source_;
  std::size_t pos_ = 0;
  int line_number_ = 0;
};

}  // namespace

ColourTable::ColourTable() : cells_(kNumCells, 0) {}

ColourTable ColourTable::Load(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError(file.string() + ": cannot open the colour table");
  std::ostringstream text;
  text << in.rdbuf();
  return Parse(text.str(), file.string());
}

ColourTable ColourTable::Parse(std::string_view text, const std::string& source) {
  LineReader reader(text, source);
  auto magic = reader.Expect("uchile_colour_table", 1);
  if (reader.Integer(magic[1], "uchile_colour_table") != kFormatVersion) {
    throw reader.Error("uchile_colour_table", "unsupported version " + std::string(magic[1]) +
                                                  " (this build reads version 1)");
  }
  auto size = reader.Expect("size", 3);
  for (int axis = 1; axis <= 3; ++axis) {
    if (reader.Integer(size[axis], "size") != kCellsPerAxis) {
      throw reader.Error("size", "expected 64 64 64 cells, got " + std::string(size[1]) + " " +
                                     std::string(size[2]) + " " + std::string(size[3]));
    }
  }
  auto order = reader.Expect("order", 3);
  if (order[1] != "y" || order[2] != "u" || order[3] != "v") {
    throw reader.Error("order", "expected 'y u v'");
  }
  auto classes = reader.Expect("classes", 1);
  if (reader.Integer(classes[1], "classes") != kNumColourClasses) {
    throw reader.Error("classes", "expected 9 classes, got " + std::string(classes[1]));
  }
  for (int id = 0; id < kNumColourClasses; ++id) {
    auto entry = reader.Expect("class", 2);
    if (reader.Integer(entry[1], "class") != id || entry[2] != kColourClassNames[id]) {
      throw reader.Error("class", "expected 'class " + std::to_string(id) + " " +
                                      std::string(kColourClassNames[id]) + "'");
    }
  }
  auto runs = reader.Expect("runs", 1);
  const long num_runs = reader.Integer(runs[1], "runs");
  if (num_runs < 1 || num_runs > kNumCells) {
    throw reader.Error("runs", "expected 1..262144 runs, got " + std::string(runs[1]));
  }
  ColourTable table;
  long cell = 0;
  for (long r = 0; r < num_runs; ++r) {
    auto run = reader.Next("runs");
    if (run.size() != 2) throw reader.Error("runs", "expected '<class id> <count>'");
    const long id = reader.Integer(run[0], "class id");
    const long count = reader.Integer(run[1], "count");
    if (id < 0 || id >= kNumColourClasses) {
      throw reader.Error("class id", "expected 0..8, got " + std::to_string(id));
    }
    if (count < 1 || cell + count > kNumCells) {
      throw reader.Error("count", "runs cover more than the 262144 cells (or count < 1)");
    }
    std::fill_n(table.cells_.begin() + cell, count, static_cast<std::uint8_t>(id));
    cell += count;
  }
  if (cell != kNumCells) {
    throw reader.Error("runs", "runs cover " + std::to_string(cell) + " cells, expected 262144");
  }
  reader.Expect("end", 0);
  return table;
}

std::string ColourTable::Serialize(const std::vector<std::string>& comment) const {
  std::ostringstream out;
  for (const std::string& line : comment) out << "# " << line << '\n';
  out << "uchile_colour_table " << kFormatVersion << "\nsize 64 64 64\norder y u v\nclasses "
      << kNumColourClasses << '\n';
  for (int id = 0; id < kNumColourClasses; ++id) {
    out << "class " << id << ' ' << kColourClassNames[id] << '\n';
  }
  std::vector<std::pair<int, int>> runs;
  for (int i = 0; i < kNumCells; ++i) {
    if (!runs.empty() && runs.back().first == cells_[i]) {
      ++runs.back().second;
    } else {
      runs.push_back({cells_[i], 1});
    }
  }
  out << "runs " << runs.size() << '\n';
  for (const auto& [id, count] : runs) out << id << ' ' << count << '\n';
  out << "end\n";
  return out.str();
}

void ColourTable::Save(const std::filesystem::path& file,
                       const std::vector<std::string>& comment) const {
  std::ofstream out(file, std::ios::binary);
  out << Serialize(comment);
  if (!out) throw ConfigError(file.string() + ": cannot write the colour table");
}

}  // namespace uchile::perception
