# The RoboCup 2005 four-legged field, ball and game constants, in SI units.
# Frame F of the field: origin at the centre spot, +x toward the sky-blue goal,
# +y to the left looking from the yellow goal, +z up. (Each team's field frame
# W turns this so that +x points at the opponent goal: docs/frames.md.)
#
# Sources (robot-and-field-data.md §4 of the shared reference data):
#   [RS-FIELD] rUNSWift 2005 FieldDef.h (nominal branch), BallDef.h, Constant.py, GLField.java;
#   [BOW] Bowdoin field page citing the 2005 rules; [U] not verified in a primary source.
field:
  length: 5.40               # m between the goal lines [RS-FIELD FIELD_LENGTH; BOW 5400 mm]
  width: 3.60                # m between the sidelines [RS-FIELD FIELD_WIDTH]
  carpet_beyond_sideline: 0.20   # m [RS-FIELD SIDE_FRINGE_WIDTH]
  carpet_beyond_goal_line: 0.30  # m [RS-FIELD GOAL_FRINGE_WIDTH]
  line_width: 0.025          # m [RS-FIELD; BOW 25 mm]
  centre_circle_diameter: 0.36   # m, line centre to line centre [RS-FIELD CIRCLE_DIAMETER; BOW]
  penalty_area_width: 1.30   # m across the field [RS-FIELD; BOW]
  penalty_area_depth: 0.65   # m from the goal line [RS-FIELD; BOW]
goal:
  width: 0.80                # m between the posts [RS-FIELD GOAL_WIDTH; BOW]
  depth: 0.30                # m behind the goal line [RS-FIELD GOAL_LENGTH]
  height: 0.30               # m [RS-FIELD GOAL_HEIGHT]
  wall_thickness: 0.02       # m of the goal's side and back walls [U: not in the sources]
beacon:
  radius: 0.05               # m [RS-FIELD BEACON_RADIUS]
  x: 1.35                    # m from the halfway line [RS-FIELD; BOW 1350 mm]
  y: 1.95                    # m: 0.15 outside the sidelines [RS-FIELD BEACON_EDGE_LINE_OFFSET_X]
  white_height: 0.20         # m of white base [U]
  band_height: 0.10          # m of each colour band; centre of the two bands at 0.30 [RS-FIELD BEACON_HEIGHT; U]
ball:
  radius: 0.042              # m [RS-FIELD BallDef.h]
  mass: 0.05                 # kg [U: not found in any source; a light plastic ball]
