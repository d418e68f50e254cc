# The simulated camera's optics and sensor effects, applied to the rendered RGB
# before the conversion to YUV (uchilsim/render/camera_model.h). Each effect can
# be switched off; with all four off the image is left unchanged bit for bit.
# Values are a plausible ERS-7 CMOS camera (soft lens, dark corners, a slightly
# blue white balance, visible noise), not a calibration.
blur:
  enabled: true
  kind: gaussian       # box (2r+1 equal taps) or gaussian (sigma = radius_px / 2)
  radius_px: 1         # px, 0..10
vignetting:
  enabled: true
  strength: 0.35       # 0..1: brightness lost at the corners (gain 1 - strength * (d/d_corner)^2)
color_cast:
  enabled: true
  gains: [1.0, 1.0, 1.08]   # R, G, B multipliers, 0..4
noise:
  enabled: true
  sigma: 0.012         # full-scale units (1.0 = 255 levels): about 3 levels
