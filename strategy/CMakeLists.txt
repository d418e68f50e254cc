# strategy: potential fields, behaviours, roles and team play arrive with the
# strategy issue; until then the engine holds the safe posture.
