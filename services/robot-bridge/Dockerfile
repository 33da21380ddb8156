# Build from the repository root: docker build -f services/robot-bridge/Dockerfile .
# Debian bookworm's ROS1 packages (rospy, tf2_ros, the message modules) are built for Python 3.11, the same minor
# as this image's interpreter; robot_bridge/ros_env.py appends their folder to sys.path when the node is imported.
FROM python:3.11.7-slim-bookworm
RUN apt-get update && apt-get install -y --no-install-recommends libgl1 libegl1 libgl1-mesa-dri \
        ros-core python3-rospy python3-tf2-ros python3-sensor-msgs python3-geometry-msgs \
        python3-visualization-msgs python3-std-msgs python3-std-srvs && rm -rf /var/lib/apt/lists/*
WORKDIR /app
COPY requirements.txt ./
COPY services/robot-bridge/requirements.in services/robot-bridge/
# The root lock pins every version; this service installs only its own subset.
RUN pip install --no-cache-dir -c requirements.txt -r services/robot-bridge/requirements.in
COPY pyproject.toml ./
COPY ovalgrasp ovalgrasp
COPY services services
COPY sim sim
RUN pip install --no-cache-dir --no-deps .
USER 10001
ENV MUJOCO_GL=egl
EXPOSE 50060 9090
CMD ["python", "-m", "robot_bridge.server", "--host", "0.0.0.0", "--port", "50060", "--metrics-port", "9090"]
