# The simulator loop (uchilsim/app/simulator.h).
camera_period_ticks: 4        # motion frames (8 ms) between camera frames: 32 ms, 31.25 fps
game_state_period_ticks: 50   # game_state at least every 0.4 s, and on every change
overview_width_px: 640        # overview camera (--video)
overview_height_px: 480
overview_period_ticks: 5      # one video frame every 40 ms (25 fps)
joint_position_noise: 0.001   # rad, standard deviation of the encoders' noise (uniform, seeded)
accelerometer_noise: 0.05     # m/s^2
team_relay:                   # the wireless between teammates (uchilsim/app/team_relay.h)
  delay: 0.05                 # s from sending to delivery (rounded up to the receiver's next camera frame)
  loss: 0.0                   # probability that a message does not reach a teammate
