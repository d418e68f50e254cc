#pragma once
// PaintWindow: the interactive mode of colour-trainer in an OpenCV highgui
// window (docs/colour-trainer.md "Painting"). Left: the current frame,
// enlarged, with the painted labels over it; right: the frame segmented by
// the table trained so far (live: retrained at the end of every stroke);
// below: the selected class, the frame, the brush and the keys.
//   left mouse button    paint the selected class (drag for a stroke)
//   0..8                 select background, pink, yellow, green, cyan, blue,
//                        red, orange, white
//   n / space, p / b     next, previous frame
//   u / z                undo the last stroke
//   + / -                brush larger, smaller
//   s                    save (the table, and the label images if asked)
//   q                    save and quit; Esc: quit without saving
// Window coordinates map to frame pixels by the enlargement (`scale`).

#include <filesystem>
#include <functional>
#include <string>

#include "tools/colour_trainer/paint_session.h"

namespace uchile::tools {

struct PaintWindowOptions {
  int scale = 3;  ///< window pixels per frame pixel
  std::string title = "colour-trainer";
  /// Called on s and q: writes what the user asked for.
  std::function<void(const PaintSession&)> save;
};

/// Runs the window until q, Esc or the window is closed. Returns true when the
/// user saved on the way out (q or closing the window), false on Esc.
/// Throws ConfigError when no window can be opened (no display).
bool RunPaintWindow(PaintSession* session, const PaintWindowOptions& options);

}  // namespace uchile::tools
