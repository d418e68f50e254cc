# perception::MotionDetector (perception/motion_detector.h): motion segmentation on
# a stabilised background (report §2.5.3). Pixel figures are for the ERS-7's 208x160.
threshold: 15          # Y levels beyond the 3x3 range of the last frame around where a pixel was
history_time: 0.07     # s a pixel that moved keeps counting as moving (motion history)
min_pixels: 4          # grid cells in the smallest blob kept
step: 2                # px between grid cells
