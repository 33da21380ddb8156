"""OVAL-Grasp's robot bridge: the Fetch over ROS1 (and a simulated stand-in), safe execution, closed-loop retry."""
