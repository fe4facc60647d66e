"""The model layer: joints, configuration spaces, and (soon) the robot and its collision world."""
