# Forward head kick (report §5.3.1 "Kick"). The front folds down (front knees at
# 122 deg, the limit) and the rear rises (rear legs nearly straight), pitching the
# body nose down so the lowered head sits just behind the ball, face down
# (hand-tuned: tilt -72, nod -15). The strike nods the face up and forward at the nod servo's top
# speed (5.8 rad/s) while the neck tilts to -75: the face hits the ball a little
# above its centre and it leaves rolling. With the nod the front legs swing far
# forward (rotators -28 to -100 deg over the same 20 frames the nod takes): the
# body lunges and the face sweeps on through the ball's region. Tuned with
# itinerary-tuner through the motion engine's path (walk stand, stand, settle,
# kick) on 3 x 3 grids of ball offsets (sweeps of ball position, lunge, strike
# frames, crouch). With the re-evolved walk (its stand) a ball 10 mm off its
# point could fall short (1.45 m) and going straight back to the stand from the
# lunge could topple the robot: the front legs are now drawn back first, and
# the tolerance is 8 mm (ten seeds: rig 1.53-1.84 m, engine 1.57-1.83 m).
#
# The first three rows, crouch, strike and follow-through, are now evolved
# (tools/learning/evolve_kick.py --kick kick_forward_head --trials 200: CMA-ES on
# their angles and frame counts, left-right symmetric, from the hand-tuned
# rows): the face starts less far down (nod -2.5),
# the rear legs spread and bend (abductors 16-29 deg) so the body pitches further
# and the lunge carries more of its weight into the ball. On the learning rig
# 3.79 m mean against 1.66 m; through the engine, ten seeds anywhere within the
# 8 mm tolerance: 3.48-4.10 m, direction within 2.3 deg, the robot standing
# (engine_simulation_test). From the centre spot it reaches the goal.
#
# The ball point moved from 200 to 210 mm: after a walk that turned (a robot
# lining up on the ball), a ball up to 13 mm nearer than 200 mm was met early
# by the lowering face, the lunge stalled against it and the body yawed past
# it: 0.04-0.09 m (itinerary-tuner --grid 13 --walk-in 0,0,0.3,2). Balls
# farther than the point do not fail so. At 210 mm the same grids roll it
# 2.2 m or more after each of five walks; standing, ten seeds 3.06-3.66 m.
# (In matches the head also tracked the ball until the kick began, and the
# face came down early at any distance; the engine now holds the stand's head.)

name: kick_forward_head
kind: kick
joints: [head_tilt, head_pan, head_nod,
         front_left_rotator, front_left_abductor, front_left_knee,
         front_right_rotator, front_right_abductor, front_right_knee,
         rear_left_rotator, rear_left_abductor, rear_left_knee,
         rear_right_rotator, rear_right_abductor, rear_right_knee]
gains: {p: 8.0, i: 0.0, d: 0.02}   # N*m/rad, N*m/(rad*s), N*m*s/rad
kick:
  ball_R: [0.210, 0.0]    # [m] ball centre in R: straight ahead, under the lowered face
  tolerance: 0.008        # [m]
  direction_deg: 0        # straight ahead
  distance: 3.37          # [m] typical roll on the carpet (median of ten seeds)
# Rows: [frames (8 ms), angles in deg in the order of `joints`].
keyframes:
  #  frames  tilt  pan  nod   FL rot abd knee   FR rot abd knee   RL rot abd knee   RR rot abd knee
  - [33,     -75,    0,  -2.5, -27.1, 2.8, 122,  -27.1, 2.8, 122,  -15.3, 29.3, 11.4,  -15.3, 29.3, 11.4]  # nose down, face down, rear legs spread
  - [20,     -75,    0,  45,  -99.8, 9.9, 122,  -99.8, 9.9, 122,   15.3, 15.9, 22.8,   15.3, 15.9, 22.8]  # strike: nod up, lunge, rear legs push
  - [13,     -75,    0,  33.2, -96.3, 8.3, 122,  -96.3, 8.3, 122,   -8.5, 21.2, 11.6,   -8.5, 21.2, 11.6]  # follow through
  - [40,     -75,    0,  40,  -28,   8, 122,    -28,   8, 122,     -2,   8,  21,     -2,   8,  21]  # front legs drawn back under the body, then
  - [60,       0,    0,   0,  -23,   8,  53,    -23,   8,  53,    -26,   8,  65,    -26,   8,  65]  # back to stand (straight from the lunge it could topple)
