// colour-table-generator: builds the colour table that segments UCHILSIM's
// frames (report §2.1), from rendered frames and their ground-truth class
// images instead of a user's clicks (the interactive trainer is a later issue).
// Regenerate the shipped table with (from the repository root, after a build):
//   build/default/bin/colour-table-generator --out config/vision/colour_table_uchilsim.txt
// The same options and build give the same file byte for byte.
//
// Method: every pixel of --frames random frames (tools/vision_frames, camera
// model on, seeded by --seed) votes for its true class in its YUV cell; a cell
// with at least --min-votes votes takes the class with the most votes. Then,
// as in §2.1, the clusters are closed: --dilations passes give each empty cell
// the most common class among its trained 26 neighbours (dilation filling the
// clusters' interior and their noise-free margins); cells still empty stay
// background. Exit status 2 means bad input.
#include <array>
#include <cstdint>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "common/config.h"
#include "perception/colour_table.h"
#include "tools/vision_frames/vision_scene.h"

namespace {

using namespace uchile;
using perception::ColourTable;

constexpr const char* kUsage = R"(usage: colour-table-generator [options]

Renders random UCHILSIM frames (ERS-7 camera, camera model on) and builds a
64x64x64 colour table from their ground-truth class images (docs/vision.md).
  --out FILE        table to write (default config/vision/colour_table_uchilsim.txt)
  --frames N        frames to render (default 1000)
  --seed N          scene and noise seed (default 2005)
  --min-votes N     votes a cell needs to be trained (default 2)
  --dilations N     closing passes into empty cells (default 2)
  --source-root DIR repository root (default: the source tree this was built from)
)";

int Run(int argc, char** argv) {
  std::filesystem::path source_root = UCHILE_SOURCE_ROOT;
  std::filesystem::path out;
  int frames = 1000, min_votes = 2, dilations = 2;
  unsigned long seed = 2005;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw ConfigError("option " + arg + ": needs a value");
      return argv[++i];
    };
    auto integer = [&](const std::string& text) {
      try {
        return std::stoi(text);
      } catch (const std::exception&) {
        throw ConfigError("option " + arg + ": expected an integer, got '" + text + "'");
      }
    };
    if (arg == "--help") {
      std::cout << kUsage;
      return 0;
    } else if (arg == "--out") {
      out = value();
    } else if (arg == "--frames") {
      frames = integer(value());
    } else if (arg == "--seed") {
      seed = static_cast<unsigned long>(integer(value()));
    } else if (arg == "--min-votes") {
      min_votes = integer(value());
    } else if (arg == "--dilations") {
      dilations = integer(value());
    } else if (arg == "--source-root") {
      source_root = value();
    } else {
      throw ConfigError("unknown option '" + arg + "' (see --help)");
    }
  }
  if (out.empty()) out = source_root / "config/vision/colour_table_uchilsim.txt";

  tools::VisionScene scene({source_root, "ERS-7", 4, true});
  std::mt19937_64 rng(seed);
  std::vector<std::array<std::uint32_t, perception::kNumColourClasses>> votes(
      ColourTable::kNumCells);
  tools::VisionSceneFrame frame;
  for (int f = 0; f < frames; ++f) {
    scene.RandomFrame(rng, &frame);
    const std::size_t n = frame.classes.pixels.size();
    for (std::size_t i = 0; i < n; ++i) {
      const int cell =
          ColourTable::PixelIndex(frame.image.y[i], frame.image.u[i], frame.image.v[i]);
      ++votes[cell][frame.classes.pixels[i]];
    }
  }

  // Majority vote per trained cell; -1 marks an empty cell.
  std::vector<int> label(ColourTable::kNumCells, -1);
  int trained = 0;
  for (int c = 0; c < ColourTable::kNumCells; ++c) {
    std::uint32_t total = 0, best = 0;
    int best_class = 0;
    for (int k = 0; k < perception::kNumColourClasses; ++k) {
      total += votes[c][k];
      if (votes[c][k] > best) {
        best = votes[c][k];
        best_class = k;
      }
    }
    if (total >= static_cast<std::uint32_t>(min_votes)) {
      label[c] = best_class;
      ++trained;
    }
  }
  // Dilation into empty cells (§2.1), each pass reading the previous one.
  const int n = ColourTable::kCellsPerAxis;
  for (int pass = 0; pass < dilations; ++pass) {
    std::vector<int> next = label;
    for (int y = 0; y < n; ++y) {
      for (int u = 0; u < n; ++u) {
        for (int v = 0; v < n; ++v) {
          const int c = ColourTable::CellIndex(y, u, v);
          if (label[c] >= 0) continue;
          std::array<int, perception::kNumColourClasses> count{};
          for (int dy = -1; dy <= 1; ++dy) {
            for (int du = -1; du <= 1; ++du) {
              for (int dv = -1; dv <= 1; ++dv) {
                const int yy = y + dy, uu = u + du, vv = v + dv;
                if (yy < 0 || uu < 0 || vv < 0 || yy >= n || uu >= n || vv >= n) continue;
                const int l = label[ColourTable::CellIndex(yy, uu, vv)];
                if (l >= 0) ++count[l];
              }
            }
          }
          int best = -1, best_count = 0;
          for (int k = 0; k < perception::kNumColourClasses; ++k) {
            if (count[k] > best_count) {
              best_count = count[k];
              best = k;
            }
          }
          next[c] = best;
        }
      }
    }
    label = std::move(next);
  }
  ColourTable table;
  std::array<int, perception::kNumColourClasses> cells_per_class{};
  for (int c = 0; c < ColourTable::kNumCells; ++c) {
    const int l = std::max(label[c], 0);
    table.SetCell(c, static_cast<perception::ColourClass>(l));
    ++cells_per_class[l];
  }
  table.Save(out,
             {"UCHILSIM colour table (ERS-7 camera, config/defaults/camera_model.yaml).",
              "Generated by: build/default/bin/colour-table-generator --frames " +
                  std::to_string(frames) + " --seed " + std::to_string(seed) + " --min-votes " +
                  std::to_string(min_votes) + " --dilations " + std::to_string(dilations),
              "Format: perception/colour_table.h, docs/vision.md."});
  std::cout << "wrote " << out.string() << ": " << trained << " trained cells of "
            << ColourTable::kNumCells << "; cells per class:";
  for (int k = 0; k < perception::kNumColourClasses; ++k) {
    std::cout << ' ' << perception::kColourClassNames[k] << '=' << cells_per_class[k];
  }
  std::cout << '\n';
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Run(argc, argv);
  } catch (const ConfigError& e) {
    std::cerr << "colour-table-generator: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "colour-table-generator: " << e.what() << '\n';
    return 1;
  }
}
