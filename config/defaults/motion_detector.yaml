# perception::MotionDetector (perception/motion_detector.h): motion segmentation on
# a stabilised background (report §2.5.3). Pixel figures are for the ERS-7's 208x160.
threshold: 15          # Y levels above the 3x3 background range that count as motion
background_rate: 1.0   # weight of the new frame in the running background, (0, 1]; 1: the last frame
history_time: 0.07     # s a pixel that moved keeps counting as moving (motion history)
min_pixels: 4          # grid cells in the smallest blob kept
step: 2                # px between grid cells
