// ColourTable: the version-1 file round-trips, and every kind of bad file is
// refused with a message naming the file, the line and the field.
#include "perception/colour_table.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "common/config.h"

namespace uchile::perception {
namespace {

ColourTable Sample() {
  ColourTable table;
  table.SetCell(ColourTable::PixelIndex(150, 80, 200), ColourClass::kOrange);
  table.SetCell(ColourTable::CellIndex(63, 63, 63), ColourClass::kWhite);
  table.SetCell(0, ColourClass::kGreen);
  return table;
}

std::string ErrorOf(const std::string& text) {
  try {
    ColourTable::Parse(text, "table.txt");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(ColourTable, ClassifiesAPixelByItsSixBitCell) {
  const ColourTable table = Sample();
  EXPECT_EQ(table.Classify(150, 80, 200), static_cast<std::uint8_t>(ColourClass::kOrange));
  EXPECT_EQ(table.Classify(151, 83, 203), static_cast<std::uint8_t>(ColourClass::kOrange));
  EXPECT_EQ(table.Classify(152, 80, 200), static_cast<std::uint8_t>(ColourClass::kBackground));
  EXPECT_EQ(table.Classify(255, 255, 255), static_cast<std::uint8_t>(ColourClass::kWhite));
}

TEST(ColourTable, RoundTripsThroughItsFileFormat) {
  const ColourTable table = Sample();
  const std::string text = table.Serialize({"a comment"});
  EXPECT_EQ(ColourTable::Parse(text, "mem"), table);
  const auto file = std::filesystem::temp_directory_path() / "uchile_colour_table_test.txt";
  table.Save(file);
  EXPECT_EQ(ColourTable::Load(file), table);
  std::filesystem::remove(file);
}

TEST(ColourTable, RefusesBadFilesNamingTheLineAndField) {
  const std::string good = Sample().Serialize();
  EXPECT_NE(ErrorOf(Replace(good, "uchile_colour_table 1", "uchile_colour_table 2"))
                .find("table.txt: line 1: uchile_colour_table: unsupported version 2"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace(good, "size 64 64 64", "size 32 32 32")).find("line 2: size"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace(good, "class 7 orange", "class 7 amber")).find("class 7 orange"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace(good, "classes 9", "classes 8")).find("classes"), std::string::npos);
  EXPECT_NE(ErrorOf(Replace(good, "\n7 1\n", "\n9 1\n")).find("class id: expected 0..8"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace(good, "\n7 1\n", "\n7 x\n")).find("count: expected an integer"),
            std::string::npos);
  // A run too few: the cells do not add up, or the next line is not "end".
  const std::string truncated = good.substr(0, good.size() - 12);
  EXPECT_NE(ErrorOf(truncated).find("table.txt: line"), std::string::npos);
  EXPECT_NE(ErrorOf("").find("ends early"), std::string::npos);
  EXPECT_NE(ErrorOf("not a table\n").find("uchile_colour_table"), std::string::npos);
  try {
    ColourTable::Load("/nonexistent/table.txt");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/table.txt"), std::string::npos);
  }
}

TEST(ColourTable, ShippedTableLoads) {
  const ColourTable table = ColourTable::Load(std::filesystem::path(UCHILE_SOURCE_ROOT) /
                                              "config/vision/colour_table_uchilsim.txt");
  int orange = 0;
  for (int c = 0; c < ColourTable::kNumCells; ++c) {
    orange += table.Cell(c) == static_cast<std::uint8_t>(ColourClass::kOrange);
  }
  EXPECT_GT(orange, 10);
}

}  // namespace
}  // namespace uchile::perception
