"""The one parallel-jaw gripper model, in Contact-GraspNet's gripper frame (ARCHITECTURE §2): z = approach,
x = closing direction, y = z × x, origin at the gripper base. Proposers, the scorer, the simulator's gripper and
the drawings all read it here, so that a change of gripper is one change. Metres."""
import numpy as np

MAX_OPENING = 0.10  # Fetch gripper, fingers fully open
CONTACT_Z = 0.1034  # origin = contact + (width / 2)·x − CONTACT_Z·z
PALM_Z = 0.066  # palm face along the approach axis
FINGERTIP_Z = 0.112
FINGER_HALF_Y = 0.012  # a finger's half-width across the closing plane
FINGER_THICKNESS = 0.012
PALM_HALF = (0.065, 0.03)  # palm half extent along x (closing) and y
APPROACH_TRAVEL = 0.10  # the executor's pre-grasp stands this far back along the approach
# Where the scorer looks for the object along the approach: from the base to just past the fingertips, within
# the open fingers (points behind the palm never count).
Z_SEGMENT = (0.0, 0.12)
CLOSING_BOX_HALF = np.array([MAX_OPENING / 2, FINGER_HALF_Y])


def outline(width: float) -> np.ndarray:
    """(6,3) points of the gripper's drawing: base, palm centre, palm ends, fingertips; `width` the opening."""
    half = max(width, 0.02) / 2
    return np.array([[0, 0, 0], [0, 0, PALM_Z], [-half, 0, PALM_Z], [half, 0, PALM_Z],
                     [-half, 0, FINGERTIP_Z], [half, 0, FINGERTIP_Z]])
