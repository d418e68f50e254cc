# perception: image + camera pose -> percepts. Its modules (colour table, runs,
# regions, objects, lines) arrive with the vision issue; until then the
# perceptual process publishes percepts that carry the camera pose only.
