#include "tools/colour_trainer/paint_window.h"

#include <cstdio>
#include <cstdlib>
#include <opencv2/core.hpp>
#include <opencv2/highgui.hpp>
#include <opencv2/imgproc.hpp>

#include "common/config.h"
#include "tools/colour_trainer/evaluation.h"

namespace uchile::tools {

namespace {

// Class colours (RGB) as uchilsim/render/image_io.cc draws class images.
constexpr std::uint8_t kClassRgb[perception::kNumColourClasses][3] = {
    {0, 0, 0},     {255, 110, 180}, {240, 215, 20}, {30, 140, 40},  {70, 180, 240},
    {20, 40, 200}, {220, 20, 20},   {255, 120, 10}, {255, 255, 255}};

cv::Vec3b Bgr(int c) { return {kClassRgb[c][2], kClassRgb[c][1], kClassRgb[c][0]}; }

constexpr int kStatusHeight = 52;
constexpr int kGap = 6;

struct State {
  PaintSession* session;
  const PaintWindowOptions* options;
  bool painting = false;
  int mouse_x = -1, mouse_y = -1;  // window pixels
  bool dirty = true;
};

void OnMouse(int event, int x, int y, int flags, void* data) {
  auto* s = static_cast<State*>(data);
  s->mouse_x = x;
  s->mouse_y = y;
  const int scale = s->options->scale;
  const int fx = x / scale, fy = y / scale;
  const bool inside = fx < s->session->frame().image.width && fy < s->session->frame().image.height;
  if (event == cv::EVENT_LBUTTONDOWN && inside) {
    s->painting = true;
    s->session->BeginStroke();
    s->session->Paint(fx, fy);
  } else if (event == cv::EVENT_MOUSEMOVE && s->painting && (flags & cv::EVENT_FLAG_LBUTTON)) {
    if (inside) s->session->PaintTo(fx, fy);
  } else if (event == cv::EVENT_LBUTTONUP && s->painting) {
    s->painting = false;
    s->session->EndStroke();
  }
  s->dirty = true;
}

cv::Mat Draw(const State& s) {
  const PaintSession& session = *s.session;
  const LabelledFrame& f = session.frame();
  const int scale = s.options->scale, w = f.image.width, h = f.image.height;
  // At least as wide as the status lines.
  cv::Mat canvas(h * scale + kStatusHeight, std::max(2 * w * scale + kGap, 760), CV_8UC3,
                 cv::Scalar(40, 40, 40));
  const sim::RgbImage rgb = YuvToRgb(f.image);
  const std::vector<std::uint8_t> segmented = Segment(session.table(), f.image);
  cv::Mat left(h, w, CV_8UC3), right(h, w, CV_8UC3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i = f.image.Index(x, y);
      cv::Vec3b p(rgb.pixels[3 * i + 2], rgb.pixels[3 * i + 1], rgb.pixels[3 * i]);
      // Painted pixels: half the class colour; background (black) as purple, to be seen.
      if (f.labels[i] != kUnlabelled) {
        const cv::Vec3b c = f.labels[i] == 0 ? cv::Vec3b(128, 0, 128) : Bgr(f.labels[i]);
        for (int k = 0; k < 3; ++k) p[k] = static_cast<std::uint8_t>((p[k] + c[k]) / 2);
      }
      left.at<cv::Vec3b>(y, x) = p;
      right.at<cv::Vec3b>(y, x) = Bgr(segmented[i]);
    }
  }
  cv::resize(left, canvas(cv::Rect(0, 0, w * scale, h * scale)), {}, scale, scale,
             cv::INTER_NEAREST);
  cv::resize(right, canvas(cv::Rect(w * scale + kGap, 0, w * scale, h * scale)), {}, scale, scale,
             cv::INTER_NEAREST);
  if (s.mouse_x >= 0 && s.mouse_x < w * scale && s.mouse_y < h * scale) {
    cv::circle(canvas, {s.mouse_x, s.mouse_y}, std::max(1, session.brush_radius_px() * scale),
               Bgr(static_cast<int>(session.selected())), 1);
  }
  const int c = static_cast<int>(session.selected());
  char line[256];
  std::snprintf(line, sizeof line,
                "class %d %s | frame %d/%d %s | brush %d px | strokes %d | samples %ld", c,
                std::string(perception::kColourClassNames[c]).c_str(), session.current() + 1,
                session.num_frames(), f.name.c_str(), session.brush_radius_px(),
                session.num_strokes(), session.samples().TotalPixels());
  const int y0 = h * scale;
  cv::rectangle(canvas, cv::Rect(4, y0 + 6, 16, 16), Bgr(c), cv::FILLED);
  cv::putText(canvas, line, {26, y0 + 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(230, 230, 230),
              1, cv::LINE_AA);
  cv::putText(
      canvas, "0-8 class  mouse paint  n/p frame  u undo  +/- brush  s save  q save+quit  Esc quit",
      {26, y0 + 42}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(170, 170, 170), 1, cv::LINE_AA);
  return canvas;
}

}  // namespace

bool RunPaintWindow(PaintSession* session, const PaintWindowOptions& options) {
  if (std::getenv("DISPLAY") == nullptr && std::getenv("WAYLAND_DISPLAY") == nullptr) {
    throw ConfigError(
        "paint: no display (DISPLAY is not set); the interactive mode needs a window");
  }
  State state{session, &options};
  try {
    // GUI_NORMAL: no toolbar (Qt backend), so the image starts at the window's top left.
    cv::namedWindow(options.title, cv::WINDOW_AUTOSIZE | cv::WINDOW_GUI_NORMAL);
  } catch (const cv::Exception& e) {
    throw ConfigError(std::string("paint: cannot open a window: ") + e.what());
  }
  cv::setMouseCallback(options.title, OnMouse, &state);
  bool saved = false;
  for (;;) {
    if (state.dirty) {
      cv::imshow(options.title, Draw(state));
      state.dirty = false;
    }
    const int key = cv::waitKey(15);
    if (cv::getWindowProperty(options.title, cv::WND_PROP_VISIBLE) < 1) {  // closed by the user
      if (options.save) options.save(*session);
      saved = true;
      break;
    }
    if (key < 0) continue;
    const int k = key & 0xFF;
    state.dirty = true;
    if (k >= '0' && k <= '8') {
      session->Select(static_cast<perception::ColourClass>(k - '0'));
    } else if (k == 'n' || k == ' ') {
      session->Next();
    } else if (k == 'p' || k == 'b') {
      session->Previous();
    } else if (k == 'u' || k == 'z') {
      session->Undo();
    } else if (k == '+' || k == '=') {
      session->SetBrushRadius(session->brush_radius_px() + 1);
    } else if (k == '-') {
      session->SetBrushRadius(session->brush_radius_px() - 1);
    } else if (k == 's') {
      if (options.save) options.save(*session);
    } else if (k == 'q') {
      if (options.save) options.save(*session);
      saved = true;
      break;
    } else if (k == 27) {
      break;
    }
  }
  cv::destroyWindow(options.title);
  cv::waitKey(1);
  return saved;
}

}  // namespace uchile::tools
