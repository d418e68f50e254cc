# Get up from lying on the left side. Lying, the body rests on its torso and the
# lower legs' rotors; pushing with the lower legs only rolls it onto its back.
# So: (1) tuck all four legs along the body (front legs forward, rear legs back,
# J1 90 deg, knees 60), which leaves only the torso and the rotor discs to roll
# over: the body must roll about 45 deg toward its belly before gravity takes
# it; (2) with the neck along the back, turn the head fully up (pan -88) and slam
# it down (pan 88 at 10 rad/s): the skull strikes the carpet behind the back and
# levers the body over onto its belly; (3) swing the legs down to the stand,
# which pushes the body up. Found by a sweep with itinerary-tuner; ten seeds
# stand in under 1 s (uchilsim/trial/test/itinerary_physics_test.cc).
name: get_up_left
kind: get_up
lying_side: left
joints: [head_tilt, head_pan, head_nod,
         front_left_rotator, front_left_abductor, front_left_knee,
         front_right_rotator, front_right_abductor, front_right_knee,
         rear_left_rotator, rear_left_abductor, rear_left_knee,
         rear_right_rotator, rear_right_abductor, rear_right_knee]
gains: {p: 8.0, i: 0.0, d: 0.02}   # N*m/rad, N*m/(rad*s), N*m*s/rad
# Rows: [frames (8 ms), angles in deg in the order of `joints`].
keyframes:
  #  frames  tilt  pan  nod   FL rot abd knee   FR rot abd knee   RL rot abd knee   RR rot abd knee
  - [25,       0,  -88,  45,   90,   8,  60,     90,   8,  60,     90,   8,  60,     90,   8,  60]  # tuck, head up
  - [3,        0,   88,  45,   90,   8,  60,     90,   8,  60,     90,   8,  60,     90,   8,  60]  # slam the head
  - [40,       0,   88,  45,   90,   8,  60,     90,   8,  60,     90,   8,  60,     90,   8,  60]  # roll onto the belly
  - [15,       0,    0,   0,  -23,   8,  53,    -23,   8,  53,    -26,   8,  65,    -26,   8,  65]  # legs down: push up
  - [40,       0,    0,   0,  -23,   8,  53,    -23,   8,  53,    -26,   8,  65,    -26,   8,  65]  # stand
