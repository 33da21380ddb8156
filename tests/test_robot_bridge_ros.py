"""The ROS1 node against a real roscore on loopback: a test publisher plays a simulated-suite frame on the Fetch
head-camera topics with a static tf tree; the node asks a real orchestrator over HTTP and publishes the grasp in
base_link, which must match the orchestrator's camera-frame grasp transformed by hand."""
import json
import os
import socket
import subprocess
import sys
import threading
import time

import cv2
import numpy as np
import pytest
from scipy.spatial.transform import Rotation


pytestmark = [pytest.mark.slow,  # Debian's rospy (1.15) still calls Condition.notifyAll
              pytest.mark.filterwarnings("ignore:notifyAll.. is deprecated:DeprecationWarning")]
TASK = "drink coffee from the mug"
CAMERA = "head_camera_rgb_optical_frame"
NODE = "robot_bridge_test"
# gripper_link in Contact-GraspNet's gripper frame, written out by hand: x_gl = z_cgn, y_gl = x_cgn, z_gl = y_cgn,
# origin 0.1034 m along the approach (the contacts' depth).
OFFSET = np.array([[0, 1, 0, 0], [0, 0, 1, 0], [1, 0, 0, 0.1034], [0, 0, 0, 1]], float)


@pytest.fixture(scope="module")
def roscore(tmp_path_factory):
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    home = tmp_path_factory.mktemp("ros_home")
    env = {"ROS_MASTER_URI": f"http://127.0.0.1:{port}", "ROS_HOME": str(home), "ROS_LOG_DIR": str(home / "log"),
           "ROS_IP": "127.0.0.1"}
    os.environ.update(env)
    p = subprocess.Popen(["roscore", "-p", str(port)], env={**os.environ, **env}, stdout=subprocess.DEVNULL,
                         stderr=subprocess.DEVNULL, start_new_session=True)
    import xmlrpc.client
    deadline = time.time() + 30
    while True:
        try:
            xmlrpc.client.ServerProxy(env["ROS_MASTER_URI"]).getSystemState("/probe")
            break
        except OSError:
            assert time.time() < deadline and p.poll() is None, "roscore did not start"
            time.sleep(0.2)
    yield env["ROS_MASTER_URI"]
    os.killpg(p.pid, 15)  # roscore's own process group: roslaunch, rosmaster, rosout
    p.wait(15)


@pytest.fixture(scope="module")
def ros(roscore):
    from robot_bridge import ros_env
    ros_env.setup()
    import rospy
    rospy.init_node(NODE, disable_signals=True)
    yield rospy
    rospy.signal_shutdown("tests done")


@pytest.fixture(scope="module")
def scene(mug_scene_dir):
    from sim.suite import load_scene
    return load_scene(mug_scene_dir)


class Player:
    """Plays one frame on the Fetch topics at 10 Hz (depth stamped 5 ms after RGB) and the static tf tree."""

    def __init__(self, ros, scene, depth_encoding="16UC1", rgb_encoding="rgb8"):
        import tf2_ros
        from geometry_msgs.msg import TransformStamped
        from sensor_msgs.msg import CameraInfo, Image
        self.ros = ros
        self.pub_rgb = ros.Publisher("/head_camera/rgb/image_raw", Image, queue_size=2)
        self.pub_depth = ros.Publisher("/head_camera/depth_registered/image_raw", Image, queue_size=2)
        self.pub_info = ros.Publisher("/head_camera/rgb/camera_info", CameraInfo, queue_size=2)
        self.tf = tf2_ros.StaticTransformBroadcaster()
        t = TransformStamped()
        t.header.frame_id, t.child_frame_id = "base_link", CAMERA
        t.header.stamp = ros.Time.now()
        T = scene.T_world_cam  # the sim world is base_link: camera → base_link
        t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = T[:3, 3]
        q = Rotation.from_matrix(T[:3, :3]).as_quat()  # x, y, z, w
        t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z, t.transform.rotation.w = q
        self.tf.sendTransform(t)
        h, w = scene.depth.shape
        rgb = scene.rgb if rgb_encoding == "rgb8" else scene.rgb[:, :, ::-1]
        self.rgb = Image(height=h, width=w, encoding=rgb_encoding, is_bigendian=0, step=w * 3,
                         data=np.ascontiguousarray(rgb).tobytes())
        self.rgb.header.frame_id = CAMERA
        mm = cv2.imread(str(scene.folder / "depth.png"), cv2.IMREAD_UNCHANGED)  # the suite's uint16 mm
        if depth_encoding == "16UC1":
            data, step, big = mm.astype("<u2").tobytes(), w * 2, 0
        else:  # 32FC1 metres, big-endian, to exercise the byte order
            data, step, big = (mm.astype(np.float32) * np.float32(0.001)).astype(">f4").tobytes(), w * 4, 1
        self.depth = Image(height=h, width=w, encoding=depth_encoding, is_bigendian=big, step=step, data=data)
        self.depth.header.frame_id = CAMERA
        K = scene.intrinsics
        self.info = CameraInfo(height=h, width=w, K=[K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1])
        self.info.header.frame_id = CAMERA
        self.running = True
        self.thread = threading.Thread(target=self._play, daemon=True)
        self.thread.start()

    def _play(self):
        while self.running and not self.ros.is_shutdown():
            now = self.ros.Time.now()
            self.info.header.stamp = self.rgb.header.stamp = now
            self.depth.header.stamp = now + self.ros.Duration(0.005)
            self.pub_info.publish(self.info)
            self.pub_rgb.publish(self.rgb)
            self.pub_depth.publish(self.depth)
            time.sleep(0.1)

    def stop(self):
        self.running = False
        self.thread.join(2)
        for p in (self.pub_rgb, self.pub_depth, self.pub_info):
            p.unregister()


class Inbox:
    def __init__(self, ros, topic, cls):
        self.msgs = []
        self.sub = ros.Subscriber(topic, cls, self.msgs.append)

    def wait(self, n=1, timeout=90):
        deadline = time.time() + timeout
        while len(self.msgs) < n:
            assert time.time() < deadline, f"nothing on {self.sub.name}"
            time.sleep(0.05)
        return self.msgs[-1]


def _matrix(pose):
    T = np.eye(4)
    q = pose.orientation
    T[:3, :3] = Rotation.from_quat([q.x, q.y, q.z, q.w]).as_matrix()
    T[:3, 3] = [pose.position.x, pose.position.y, pose.position.z]
    return T


def _angle_deg(A, B):
    return float(np.degrees(Rotation.from_matrix(A[:3, :3].T @ B[:3, :3]).magnitude()))


@pytest.mark.parametrize("depth_encoding,rgb_encoding", [("16UC1", "rgb8"), ("32FC1", "bgr8")])
def test_node_publishes_the_grasp_in_base_link(ros, orchestrator, scene, depth_encoding, rgb_encoding):
    from geometry_msgs.msg import PoseStamped
    from sensor_msgs.msg import Image
    from std_msgs.msg import String
    from visualization_msgs.msg import MarkerArray

    from ovalgrasp.client import OvalGraspClient
    from robot_bridge.loop import OrchestratorPlanner
    from robot_bridge.ros_node import BridgeNode
    node = BridgeNode(OrchestratorPlanner(orchestrator))
    inbox = {name: Inbox(ros, f"/{NODE}/{name}", cls) for name, cls in
             [("grasp", PoseStamped), ("pre_grasp", PoseStamped), ("grasps", MarkerArray), ("overlay", Image),
              ("response", String)]}
    player = Player(ros, scene, depth_encoding, rgb_encoding)
    try:
        task_pub = ros.Publisher(f"/{NODE}/task", String, queue_size=1)
        deadline = time.time() + 20
        while node.frames == 0 or task_pub.get_num_connections() == 0:  # frames paired, the node listening
            assert time.time() < deadline, "no paired frame"
            time.sleep(0.05)
        task_pub.publish(String(TASK))
        answer = json.loads(inbox["response"].wait().data)
        grasp, pre = inbox["grasp"].wait(), inbox["pre_grasp"].wait()
    finally:
        player.stop()
        task_pub.unregister()
        for sub in node.subs + [i.sub for i in inbox.values()]:
            sub.unregister()
    sel = answer["response"]["selected_grasp"]
    assert sel is not None and answer["selected"]["rank"] == 0
    # The same frame sent straight from the suite's files gives the same answer: the conversions lost nothing.
    direct = OvalGraspClient(orchestrator).grasp((scene.folder / "rgb.png").read_bytes(),
                                                (scene.folder / "depth.png").read_bytes(),
                                                scene.intrinsics.as_dict(), TASK, scene.T_world_cam, {"top_k": 5})
    np.testing.assert_allclose(direct["selected_grasp"]["T_cam_grasp"], sel["T_cam_grasp"], atol=1e-6)
    # By hand: camera → base_link, then the gripper_link offset.
    expected = scene.T_world_cam @ np.array(sel["T_cam_grasp"]) @ OFFSET
    got = _matrix(grasp.pose)
    assert grasp.header.frame_id == "base_link" and pre.header.frame_id == "base_link"
    err_m, err_deg = float(np.linalg.norm(got[:3, 3] - expected[:3, 3])), _angle_deg(got, expected)
    print(f"grasp in base_link vs by hand ({depth_encoding}, {rgb_encoding}): {err_m:.2e} m, {err_deg:.2e}°")
    assert err_m < 0.001 and err_deg < 0.5
    pre_expected = expected[:3, 3] - 0.10 * expected[:3, 0]
    assert np.linalg.norm(_matrix(pre.pose)[:3, 3] - pre_expected) < 0.001
    markers = inbox["grasps"].wait().markers
    assert markers[0].action == 3 and len(markers) >= 2  # DELETEALL, then one arrow per candidate
    assert all(m.header.frame_id == "base_link" for m in markers[1:])
    assert (markers[1].color.g, markers[1].color.r) == (pytest.approx(0.9), pytest.approx(0.1))  # selected
    overlay = inbox["overlay"].wait()
    assert (overlay.height, overlay.width, overlay.encoding) == (480, 640, "rgb8")
    img = np.frombuffer(overlay.data, np.uint8).reshape(480, 640, 3)
    assert (img != scene.rgb).any()  # the candidates are drawn


def test_estop_topic_aborts_the_executor(ros, scene):
    from std_msgs.msg import Bool

    from robot_bridge.core import gripper_link_from_cgn
    from robot_bridge.ros_node import BridgeNode
    from robot_bridge.sim_backend import MujocoExecutor, SimWorld
    executor = MujocoExecutor(SimWorld(scene.world()), realtime=1.0)
    node = BridgeNode(executor=executor, estop_topic="/test_estop")
    estop = ros.Publisher("/test_estop", Bool, queue_size=1)
    deadline = time.time() + 10
    while estop.get_num_connections() == 0:
        assert time.time() < deadline
        time.sleep(0.05)
    # A top-down grasp over the table, 10 cm above it: approach, close on air, ... (paced to the wall clock).
    T_cgn = np.eye(4)
    T_cgn[:3, :3] = [[0, 1, 0], [1, 0, 0], [0, 0, -1]]
    T_cgn[:3, 3] = [0.8, 0.3, 0.72 + 0.25]
    result = {}
    t = threading.Thread(target=lambda: result.update(r=executor.execute(gripper_link_from_cgn(T_cgn), 0.05, 0.1)))
    t0 = time.perf_counter()
    t.start()
    time.sleep(0.15)  # inside the 0.25 s approach
    estop.publish(Bool(True))
    t.join(10)
    r = result["r"]
    assert r.aborted and not r.success and r.reason == "aborted by e-stop" and r.phase in ("approach", "close"), r
    assert time.perf_counter() - t0 < 0.6
    for sub in node.subs:
        sub.unregister()


def test_node_runs_as_its_own_process_with_ros_parameters(ros, orchestrator):
    """`python -m robot_bridge.ros_node _param:=value` registers with the master, subscribing where it is told."""
    import xmlrpc.client
    p = subprocess.Popen([sys.executable, "-m", "robot_bridge.ros_node", f"_orchestrator_url:={orchestrator}",
                          "_rgb_topic:=/test_cam/rgb", "_estop_type:=empty"], env=dict(os.environ),
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    master = xmlrpc.client.ServerProxy(os.environ["ROS_MASTER_URI"])
    try:
        # The node registers its topics one by one: wait for all of them (a loaded machine may take seconds).
        wanted_subs = ("/test_cam/rgb", "/head_camera/depth_registered/image_raw", "/oval_grasp/estop")
        deadline = time.time() + 30
        while True:
            _, _, (pubs, subs, _) = master.getSystemState("/probe")
            subs, pubs = dict((t, n) for t, n in subs), dict((t, n) for t, n in pubs)
            if (all("/oval_grasp_bridge" in subs.get(t, []) for t in wanted_subs)
                    and "/oval_grasp_bridge" in pubs.get("/oval_grasp_bridge/grasp", [])):
                break
            assert p.poll() is None, "the node exited"
            assert time.time() < deadline, f"the node did not register all its topics: subs {subs}, pubs {pubs}"
            time.sleep(0.2)
    finally:
        p.terminate()
        p.wait(15)
