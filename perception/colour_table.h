#pragma once
// ColourTable: the 64x64x64 YUV look-up table of colour classes of the
// UChile1 2005 technical report §2.1. A pixel (Y, U, V), each 0..255, is
// classified by the cell (Y >> 2, U >> 2, V >> 2).
//
// File format (version 1, text, docs/vision.md "Colour table files"):
//   # comment lines anywhere before `runs`
//   uchile_colour_table 1        magic and version
//   size 64 64 64                cells along Y, U, V (only 64 64 64 is valid)
//   order y u v                  cell index = (y * 64 + u) * 64 + v, v fastest
//   classes 9                    then one line per class: "class <id> <name>",
//   class 0 background           ids 0..8 with exactly the names of
//   ...                          perception/colour_class.h, in order
//   runs <N>                     then N lines "<class id> <count>": the cells in
//   0 4031                       index order, run-length encoded; the counts
//   ...                          sum to 262144
//   end
// Requires: nothing. Provides: Classify() per pixel (no allocation).
// Errors: Load/Parse throw ConfigError naming the file, the line and the field
// (wrong magic, unsupported version, wrong size, a class table that differs,
// an unknown class id, counts that do not sum to the table size, truncation).

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "perception/colour_class.h"

namespace uchile::perception {

class ColourTable {
 public:
  static constexpr int kCellsPerAxis = 64;
  static constexpr int kShift = 2;  // 256 levels -> 64 cells
  static constexpr int kNumCells = kCellsPerAxis * kCellsPerAxis * kCellsPerAxis;
  static constexpr int kFormatVersion = 1;

  /// All cells background.
  ColourTable();

  /// Reads a version-1 file; throws ConfigError naming the file, line and field.
  static ColourTable Load(const std::filesystem::path& file);
  /// Parses the text of a file; `source` names it in error messages.
  static ColourTable Parse(std::string_view text, const std::string& source);
  /// The file text; `comment` lines (without '#') go at the top.
  std::string Serialize(const std::vector<std::string>& comment = {}) const;
  /// Writes Serialize(comment) to `file`; throws ConfigError if it cannot.
  void Save(const std::filesystem::path& file, const std::vector<std::string>& comment = {}) const;

  static int CellIndex(int y_cell, int u_cell, int v_cell) {
    return (y_cell * kCellsPerAxis + u_cell) * kCellsPerAxis + v_cell;
  }
  static int PixelIndex(std::uint8_t y, std::uint8_t u, std::uint8_t v) {
    return CellIndex(y >> kShift, u >> kShift, v >> kShift);
  }
  std::uint8_t Classify(std::uint8_t y, std::uint8_t u, std::uint8_t v) const {
    return cells_[static_cast<std::size_t>(PixelIndex(y, u, v))];
  }
  std::uint8_t Cell(int index) const { return cells_[static_cast<std::size_t>(index)]; }
  void SetCell(int index, ColourClass c) {
    cells_[static_cast<std::size_t>(index)] = static_cast<std::uint8_t>(c);
  }
  const std::uint8_t* data() const { return cells_.data(); }

  bool operator==(const ColourTable&) const = default;

 private:
  std::vector<std::uint8_t> cells_;  // kNumCells class ids
};

}  // namespace uchile::perception
