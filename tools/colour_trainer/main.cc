// colour-trainer: trains vision's 64x64x64 YUV colour table from recorded
// frames (UChile1 2005 technical report §2.1; docs/colour-trainer.md).
//   colour-trainer train ...       from annotation files (or UCHILSIM ground truth)
//   colour-trainer paint ...       interactively, painting regions in a window
//   colour-trainer score ...       a table's accuracy and confusion matrix on annotated frames
//   colour-trainer sim-frames ...  UCHILSIM frames with their ground-truth class images
// It replaces colour-table-generator: the shipped UCHILSIM table is
//   colour-trainer train --sim-train 1000 --sim-seed 2005 --min-votes 2 --median off
//     --dilation 1 --dilation-passes 2 --dilate-background --erosion off
//     --out config/vision/colour_table_uchilsim.txt
// Exit status: 0 done, 2 bad input (the message names the file and field), 1 other failures.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "common/config.h"
#include "perception/colour_table.h"
#include "tools/colour_trainer/evaluation.h"
#include "tools/colour_trainer/frame_io.h"
#include "tools/colour_trainer/paint_session.h"
#include "tools/colour_trainer/paint_window.h"
#include "tools/colour_trainer/table_trainer.h"
#include "tools/vision_frames/vision_scene.h"
#include "uchilsim/render/image_io.h"

namespace {

namespace fs = std::filesystem;
using namespace uchile;
using tools::LabelledFrame;

constexpr const char* kUsage =
    R"(usage: colour-trainer COMMAND [options]   (COMMAND --help for its options)

Trains vision's 64x64x64 YUV colour table (report §2.1) from recorded frames.
  train       from annotations: label images, per-class masks or polygons per frame,
              or UCHILSIM's ground-truth class images; writes the table and a report
  paint       interactively: paint regions of each class on the frames in a window,
              with undo, frame stepping and the live segmentation
  score       score a table (a trained one, the shipped one) on annotated frames
  sim-frames  render UCHILSIM frames with their ground-truth class images (PNG)
Docs: docs/colour-trainer.md. Exit status 2: bad input (the message names the file).
)";

constexpr const char* kFrameOptions =
    R"(Frames (each option may be repeated; docs/colour-trainer.md "Inputs"):
  --train PATH        training frames: an LCM log of camera_frame_t (every */camera
                      channel), a .png, a raw planar .yuv, or a folder of .png/.yuv
  --channel NAME      only this LCM channel (e.g. red1/camera)
  --raw-size WxH      size of .yuv frames (default 208x160, ERS-7)
  --labels DIR        where annotations are looked up (default: next to each frame):
                      N_classes.png, N_mask_<class>.png, N_polygons.yaml for frame N
Training (report §2.1; steps in this order, each can be switched off):
  --min-votes N       samples a cell needs (default 1)
  --median R|off      median (majority) mask over the table, radius R cells (default 1)
  --dilation R|off    dilation of the relevant clusters, radius R cells (default 1)
  --dilation-passes N passes of the dilation (default 4)
  --dilate-background let background grow in the dilation too (off by default)
  --erosion R|off     erosion of what the dilation added, radius R cells (default 1)
  --out FILE          the table to write (vision's format, perception/colour_table.h)
)";

constexpr const char* kTrainUsage = R"(usage: colour-trainer train [options] --out FILE

Trains the table from annotated frames; every labelled pixel is a sample.
  --test PATH         held-out frames (as --train) for the report's confusion matrix
  --hold-out K        every K-th annotated --train frame is held out (scored, not trained)
  --sim-train N       also N UCHILSIM frames rendered here, labelled by their ground truth
  --sim-test N        N held-out UCHILSIM frames
  --sim-seed S        scene and camera-noise seed of --sim-train (default 2005)
  --sim-test-seed S   the same of --sim-test (default 7)
  --no-camera-model   UCHILSIM frames without camera noise
  --report DIR        write DIR/report.md (per-class samples, confusion matrix on the
                      held-out frames) and DIR/side_by_side.png (original | segmented | labels)
  --picture-frames N  held-out frames in the picture (default 4)
)";

constexpr const char* kPaintUsage = R"(usage: colour-trainer paint [options] --out FILE

Opens a window on the --train frames. Left: the frame with what you painted;
right: the segmentation by the table trained so far. Annotations found for a
frame count as painted. Keys: 0-8 class (0 background, 1 pink, 2 yellow,
3 green, 4 cyan, 5 blue, 6 red, 7 orange, 8 white); mouse: paint; n/space,
p/b: next, previous frame; u/z: undo; +/-: brush; s: save; q: save and quit;
Esc: quit without saving.
  --save-labels DIR   on save also write DIR/N_classes.png for every painted frame
  --scale N           window pixels per frame pixel (default 3)
  --brush R           brush radius in frame pixels (default 3)
)";

constexpr const char* kSimUsage = R"(usage: colour-trainer sim-frames --out DIR [options]

Renders random UCHILSIM scenes (ERS-7 camera, tools/vision_frames) and writes each frame
as DIR/sim_NNNN.png (RGB after the camera model, what the robot sees) with its per-pixel
ground truth DIR/sim_NNNN_classes.png (class ids 0..8, perception/colour_class.h), the
annotation `colour-trainer train --train DIR` reads.
  --count N           frames (default 20)
  --seed S            scene and noise seed (default 2005)
  --no-camera-model   frames without camera noise
)";

struct Args {
  std::vector<std::string> words;
  std::size_t i = 0;
  bool Done() const { return i >= words.size(); }
  std::string Next() { return words[i++]; }
  std::string Value(const std::string& option) {
    if (Done()) throw ConfigError("option " + option + ": needs a value");
    return Next();
  }
};

int Integer(const std::string& option, const std::string& text, int lo, int hi) {
  int value = 0;
  try {
    std::size_t used = 0;
    value = std::stoi(text, &used);
    if (used != text.size()) throw std::invalid_argument(text);
  } catch (const std::exception&) {
    throw ConfigError("option " + option + ": expected an integer, got '" + text + "'");
  }
  if (value < lo || value > hi) {
    throw ConfigError("option " + option + ": expected " + std::to_string(lo) + ".." +
                      std::to_string(hi) + ", got " + text);
  }
  return value;
}

// "off" or a radius.
void RadiusOrOff(const std::string& option, const std::string& text, bool* on, int* radius) {
  if (text == "off") {
    *on = false;
  } else {
    *on = true;
    *radius = Integer(option, text, 1, 4);
  }
}

struct Common {
  std::vector<fs::path> train, test;
  tools::FrameReadOptions read;
  tools::TableTrainer::Params params;
  fs::path out;
  std::string command_line;
};

// Parses an option shared by train and paint; false if it is not one.
bool CommonOption(const std::string& arg, Args* args, Common* c) {
  if (arg == "--train") {
    c->train.push_back(args->Value(arg));
  } else if (arg == "--channel") {
    c->read.channel = args->Value(arg);
  } else if (arg == "--raw-size") {
    const std::string v = args->Value(arg);
    const auto x = v.find('x');
    if (x == std::string::npos)
      throw ConfigError("option --raw-size: expected WxH, got '" + v + "'");
    c->read.raw_width_px = Integer(arg, v.substr(0, x), 1, 4096);
    c->read.raw_height_px = Integer(arg, v.substr(x + 1), 1, 4096);
  } else if (arg == "--labels") {
    c->read.labels_folder = args->Value(arg);
  } else if (arg == "--min-votes") {
    c->params.min_votes = Integer(arg, args->Value(arg), 1, 1000000);
  } else if (arg == "--median") {
    RadiusOrOff(arg, args->Value(arg), &c->params.median, &c->params.median_radius);
  } else if (arg == "--dilation") {
    RadiusOrOff(arg, args->Value(arg), &c->params.dilation, &c->params.dilation_radius);
  } else if (arg == "--dilation-passes") {
    c->params.dilation_passes = Integer(arg, args->Value(arg), 1, 16);
  } else if (arg == "--dilate-background") {
    c->params.dilate_background = true;
  } else if (arg == "--erosion") {
    RadiusOrOff(arg, args->Value(arg), &c->params.erosion, &c->params.erosion_radius);
  } else if (arg == "--out") {
    c->out = args->Value(arg);
  } else {
    return false;
  }
  return true;
}

std::vector<LabelledFrame> ReadAll(const std::vector<fs::path>& inputs,
                                   const tools::FrameReadOptions& read) {
  std::vector<LabelledFrame> frames;
  for (const fs::path& input : inputs) {
    for (LabelledFrame& f : tools::ReadFrames(input, read)) frames.push_back(std::move(f));
  }
  return frames;
}

void AddSamples(const LabelledFrame& f, tools::ColourSamples* samples) {
  for (std::size_t i = 0; i < f.labels.size(); ++i) {
    if (f.labels[i] == tools::kUnlabelled) continue;
    samples->Add(f.image.y[i], f.image.u[i], f.image.v[i],
                 static_cast<perception::ColourClass>(f.labels[i]));
  }
}

LabelledFrame FromScene(const tools::VisionSceneFrame& s, const std::string& name) {
  LabelledFrame f;
  f.name = name;
  f.source = "UCHILSIM frame " + name;
  f.image = s.image;
  f.labels = s.classes.pixels;
  return f;
}

void SaveTable(const perception::ColourTable& table, const Common& c, const std::string& what) {
  if (c.out.empty()) throw ConfigError("option --out: the table file is required");
  table.Save(c.out,
             {"Colour table trained by colour-trainer (docs/colour-trainer.md) from " + what + ".",
              "Command (outputs left out): colour-trainer" + c.command_line,
              "Format: perception/colour_table.h, docs/vision.md."});
}

int Train(Args* args, Common* c) {
  int sim_train = 0, sim_test = 0, picture_frames = 4, hold_out = 0;
  unsigned long sim_seed = 2005, sim_test_seed = 7;
  bool camera_model = true;
  fs::path report_dir;
  while (!args->Done()) {
    const std::string arg = args->Next();
    if (arg == "--help") {
      std::cout << kTrainUsage << kFrameOptions;
      return 0;
    } else if (CommonOption(arg, args, c)) {
    } else if (arg == "--test") {
      c->test.push_back(args->Value(arg));
    } else if (arg == "--hold-out") {
      hold_out = Integer(arg, args->Value(arg), 2, 1000);
    } else if (arg == "--sim-train") {
      sim_train = Integer(arg, args->Value(arg), 0, 100000);
    } else if (arg == "--sim-test") {
      sim_test = Integer(arg, args->Value(arg), 0, 100000);
    } else if (arg == "--sim-seed") {
      sim_seed = static_cast<unsigned long>(Integer(arg, args->Value(arg), 0, 2147483647));
    } else if (arg == "--sim-test-seed") {
      sim_test_seed = static_cast<unsigned long>(Integer(arg, args->Value(arg), 0, 2147483647));
    } else if (arg == "--no-camera-model") {
      camera_model = false;
    } else if (arg == "--report") {
      report_dir = args->Value(arg);
    } else if (arg == "--picture-frames") {
      picture_frames = Integer(arg, args->Value(arg), 0, 100);
    } else {
      throw ConfigError("train: unknown option '" + arg + "' (see colour-trainer train --help)");
    }
  }
  if (c->out.empty()) throw ConfigError("option --out: the table file is required (see --help)");
  if (c->train.empty() && sim_train == 0) {
    throw ConfigError("train: no training frames (give --train PATH or --sim-train N)");
  }
  const tools::TableTrainer trainer(c->params);
  tools::TrainingReport report;
  tools::ColourSamples samples;
  // Recorded frames first (all in memory: a few hundred at most), then simulated ones, streamed.
  std::vector<LabelledFrame> train = ReadAll(c->train, c->read);
  std::vector<LabelledFrame> held_out;
  int unannotated = 0, annotated = 0;
  std::string first_unannotated;
  for (LabelledFrame& f : train) {
    if (f.labels.empty()) {
      if (unannotated++ == 0) first_unannotated = f.source;
      continue;
    }
    if (hold_out > 0 && ++annotated % hold_out == 0) {
      held_out.push_back(std::move(f));
      continue;
    }
    AddSamples(f, &samples);
    ++report.train_labelled_frames;
  }
  if (unannotated > 0) {
    std::cerr << "colour-trainer: " << unannotated << " training frame(s) without annotations "
              << "skipped (the first: " << first_unannotated << ")\n";
  }
  report.train_frames = static_cast<int>(train.size() - held_out.size());
  std::unique_ptr<tools::VisionScene> scene;
  if (sim_train > 0 || sim_test > 0) {
    scene = std::make_unique<tools::VisionScene>(
        tools::VisionScene::Options{UCHILE_SOURCE_ROOT, "ERS-7", 4, camera_model});
  }
  tools::VisionSceneFrame scene_frame;
  std::mt19937_64 train_rng(sim_seed), test_rng(sim_test_seed);
  for (int i = 0; i < sim_train; ++i) {
    scene->RandomFrame(train_rng, &scene_frame);
    AddSamples(FromScene(scene_frame, "sim_" + std::to_string(i)), &samples);
    ++report.train_frames;
    ++report.train_labelled_frames;
  }
  if (samples.TotalPixels() == 0) {
    throw ConfigError("train: the training frames hold no labelled pixel (annotations missing?)");
  }
  const perception::ColourTable table = trainer.Train(samples, &report.stats);
  SaveTable(
      table, *c,
      std::to_string(report.train_labelled_frames) + " annotated frames, " + trainer.Describe());

  std::vector<LabelledFrame> test = ReadAll(c->test, c->read);
  for (LabelledFrame& f : held_out) test.push_back(std::move(f));
  for (int i = 0; i < sim_test; ++i) {
    scene->RandomFrame(test_rng, &scene_frame);
    test.push_back(FromScene(scene_frame, "sim_test_" + std::to_string(i)));
  }
  std::vector<const LabelledFrame*> picture;
  for (const LabelledFrame& f : test) {
    report.confusion.Add(table, f);
    report.test_labelled_frames += !f.labels.empty();
    if (static_cast<int>(picture.size()) < picture_frames) picture.push_back(&f);
  }
  report.test_frames = static_cast<int>(test.size());
  report.table_file = c->out.string();
  report.params = trainer.Describe();
  report.samples_per_class = samples.PixelsPerClass();
  if (!report_dir.empty()) {
    fs::create_directories(report_dir);
    if (picture.empty()) {  // no held-out frames: show training frames
      for (const LabelledFrame& f : train) {
        if (static_cast<int>(picture.size()) < picture_frames) picture.push_back(&f);
      }
    }
    if (!picture.empty()) {
      report.picture_file = (report_dir / "side_by_side.png").string();
      sim::WritePng(tools::SideBySide(table, picture, 2), report.picture_file);
    }
    std::ofstream(report_dir / "report.md") << report.Markdown();
  }
  std::printf("wrote %s: %d training frames (%d annotated), %ld samples; %s\n", c->out.c_str(),
              report.train_frames, report.train_labelled_frames, samples.TotalPixels(),
              report.params.c_str());
  if (report.confusion.Total() > 0) {
    std::printf(
        "held-out: %d frames, %ld labelled pixels, accuracy %.2f%% over the relevant classes, "
        "%.2f%% over all\n",
        report.test_labelled_frames, report.confusion.Total(),
        100 * report.confusion.RelevantAccuracy(), 100 * report.confusion.Accuracy());
  }
  if (!report_dir.empty()) std::printf("report: %s\n", (report_dir / "report.md").c_str());
  return 0;
}

int Paint(Args* args, Common* c) {
  fs::path save_labels;
  tools::PaintWindowOptions window;
  int brush = 3;
  while (!args->Done()) {
    const std::string arg = args->Next();
    if (arg == "--help") {
      std::cout << kPaintUsage << kFrameOptions;
      return 0;
    } else if (CommonOption(arg, args, c)) {
    } else if (arg == "--save-labels") {
      save_labels = args->Value(arg);
    } else if (arg == "--scale") {
      window.scale = Integer(arg, args->Value(arg), 1, 8);
    } else if (arg == "--brush") {
      brush = Integer(arg, args->Value(arg), 0, 20);
    } else {
      throw ConfigError("paint: unknown option '" + arg + "' (see colour-trainer paint --help)");
    }
  }
  if (c->out.empty()) throw ConfigError("option --out: the table file is required (see --help)");
  if (c->train.empty()) throw ConfigError("paint: no frames (give --train PATH)");
  tools::PaintSession session(ReadAll(c->train, c->read), c->params);
  session.SetBrushRadius(brush);
  const tools::TableTrainer trainer(c->params);
  window.save = [&](const tools::PaintSession& s) {
    SaveTable(s.table(), *c,
              std::to_string(s.num_frames()) + " painted frames, " + trainer.Describe());
    if (!save_labels.empty()) {
      fs::create_directories(save_labels);
      for (const LabelledFrame& f : s.frames()) {
        const bool painted = std::any_of(f.labels.begin(), f.labels.end(),
                                         [](std::uint8_t l) { return l != tools::kUnlabelled; });
        if (painted) {
          tools::WriteLabelImage(f.labels, f.image.width, f.image.height,
                                 save_labels / (f.name + "_classes.png"));
        }
      }
    }
    std::printf("saved %s: %ld samples in %d strokes\n", c->out.c_str(), s.samples().TotalPixels(),
                s.num_strokes());
    std::fflush(stdout);
  };
  const bool saved = tools::RunPaintWindow(&session, window);
  if (!saved) std::printf("quit without saving\n");
  return 0;
}

constexpr const char* kScoreUsage = R"(usage: colour-trainer score --table FILE [options]

Scores a colour table on annotated frames: pixel accuracy and the confusion matrix.
  --table FILE        the table (vision's format)
  --test PATH         annotated frames (as train's --train; repeatable)
  --labels DIR, --channel NAME, --raw-size WxH   as for train
  --sim-test N        N UCHILSIM frames with their ground truth
  --sim-test-seed S   their seed (default 7)
  --report DIR        DIR/report.md and DIR/side_by_side.png
)";

int Score(Args* args, Common* c) {
  fs::path table_file, report_dir;
  int sim_test = 0;
  unsigned long sim_test_seed = 7;
  while (!args->Done()) {
    const std::string arg = args->Next();
    if (arg == "--help") {
      std::cout << kScoreUsage;
      return 0;
    } else if (arg == "--table") {
      table_file = args->Value(arg);
    } else if (arg == "--test") {
      c->test.push_back(args->Value(arg));
    } else if (arg == "--labels" || arg == "--channel" || arg == "--raw-size") {
      CommonOption(arg, args, c);
    } else if (arg == "--sim-test") {
      sim_test = Integer(arg, args->Value(arg), 0, 100000);
    } else if (arg == "--sim-test-seed") {
      sim_test_seed = static_cast<unsigned long>(Integer(arg, args->Value(arg), 0, 2147483647));
    } else if (arg == "--report") {
      report_dir = args->Value(arg);
    } else {
      throw ConfigError("score: unknown option '" + arg + "' (see colour-trainer score --help)");
    }
  }
  if (table_file.empty()) throw ConfigError("option --table: the table to score is required");
  const perception::ColourTable table = perception::ColourTable::Load(table_file);
  std::vector<LabelledFrame> test = ReadAll(c->test, c->read);
  if (sim_test > 0) {
    tools::VisionScene scene({UCHILE_SOURCE_ROOT, "ERS-7", 4, true});
    std::mt19937_64 rng(sim_test_seed);
    tools::VisionSceneFrame f;
    for (int i = 0; i < sim_test; ++i) {
      scene.RandomFrame(rng, &f);
      test.push_back(FromScene(f, "sim_test_" + std::to_string(i)));
    }
  }
  tools::TrainingReport report;
  report.table_file = table_file.string();
  report.params = "(scored only)";
  std::vector<const LabelledFrame*> picture;
  for (const LabelledFrame& f : test) {
    report.confusion.Add(table, f);
    report.test_labelled_frames += !f.labels.empty();
    if (picture.size() < 4 && !f.labels.empty()) picture.push_back(&f);
  }
  report.test_frames = static_cast<int>(test.size());
  if (report.confusion.Total() == 0) {
    throw ConfigError("score: no annotated frames to score on (give --test PATH or --sim-test N)");
  }
  if (!report_dir.empty()) {
    fs::create_directories(report_dir);
    report.picture_file = (report_dir / "side_by_side.png").string();
    sim::WritePng(tools::SideBySide(table, picture, 2), report.picture_file);
    std::ofstream(report_dir / "report.md") << report.Markdown();
  }
  std::printf(
      "%s on %d frames, %ld labelled pixels: accuracy %.2f%% over the relevant classes, "
      "%.2f%% over all\n",
      table_file.c_str(), report.test_labelled_frames, report.confusion.Total(),
      100 * report.confusion.RelevantAccuracy(), 100 * report.confusion.Accuracy());
  return 0;
}

int SimFrames(Args* args) {
  fs::path out;
  int count = 20;
  unsigned long seed = 2005;
  bool camera_model = true;
  while (!args->Done()) {
    const std::string arg = args->Next();
    if (arg == "--help") {
      std::cout << kSimUsage;
      return 0;
    } else if (arg == "--out") {
      out = args->Value(arg);
    } else if (arg == "--count") {
      count = Integer(arg, args->Value(arg), 1, 100000);
    } else if (arg == "--seed") {
      seed = static_cast<unsigned long>(Integer(arg, args->Value(arg), 0, 2147483647));
    } else if (arg == "--no-camera-model") {
      camera_model = false;
    } else {
      throw ConfigError("sim-frames: unknown option '" + arg + "' (see --help)");
    }
  }
  if (out.empty()) throw ConfigError("option --out: the folder is required (see --help)");
  fs::create_directories(out);
  tools::VisionScene scene({UCHILE_SOURCE_ROOT, "ERS-7", 4, camera_model});
  std::mt19937_64 rng(seed);
  tools::VisionSceneFrame frame;
  for (int i = 0; i < count; ++i) {
    scene.RandomFrame(rng, &frame);
    char name[32];
    std::snprintf(name, sizeof name, "sim_%04d", i);
    sim::WritePng(frame.rgb, out / (std::string(name) + ".png"));
    tools::WriteLabelImage(frame.classes.pixels, frame.classes.width, frame.classes.height,
                           out / (std::string(name) + "_classes.png"));
  }
  std::printf("wrote %d frames and their class images to %s\n", count, out.c_str());
  return 0;
}

int Run(int argc, char** argv) {
  Args args;
  for (int i = 1; i < argc; ++i) args.words.emplace_back(argv[i]);
  if (args.Done()) {
    std::cerr << kUsage;
    return 2;
  }
  const std::string command = args.Next();
  Common common;
  // The table's comment: the command without where its outputs go, so that
  // the same training gives the same file wherever it is written.
  common.command_line = " " + command;
  for (std::size_t i = 1; i < args.words.size(); ++i) {
    const std::string& w = args.words[i];
    if ((w == "--out" || w == "--report" || w == "--save-labels") && i + 1 < args.words.size()) {
      ++i;
      continue;
    }
    common.command_line += " " + w;
  }
  if (command == "--help" || command == "-h" || command == "help") {
    std::cout << kUsage;
    return 0;
  } else if (command == "train") {
    return Train(&args, &common);
  } else if (command == "paint") {
    return Paint(&args, &common);
  } else if (command == "score") {
    return Score(&args, &common);
  } else if (command == "sim-frames") {
    return SimFrames(&args);
  }
  throw ConfigError("unknown command '" + command +
                    "' (train, paint, score or sim-frames; see --help)");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Run(argc, argv);
  } catch (const ConfigError& e) {
    std::cerr << "colour-trainer: " << e.what() << '\n';
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "colour-trainer: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "colour-trainer: " << e.what() << '\n';
    return 1;
  }
}
