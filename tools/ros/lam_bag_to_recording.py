#!/usr/bin/python3
"""A ROS 1 bag as a lam recording (docs/learning.md, "ROS bags"): lamrun learn runs this for
every .bag it is given. The bag is read with Debian's python3-rosbag, never by hand; the topics
come from a mapping file (JSON; every key has a default, below). The recording is sampled at a
fixed rate, each stream holding its latest message; the touching relations, which a bag does not
hold, are computed from the objects' poses and the sizes the mapping gives.

    lam_bag_to_recording.py BAG OUT.csv [MAPPING.json]

Exit 2 with "BAG: what is wrong" on stderr when the bag cannot be read or lacks a mapped topic.
"""

import json
import math
import sys

DEFAULTS = {
    # geometry_msgs/PoseStamped of the tool centre point, world frame; or, when "ee_tf" is set,
    # the transform parent -> child in tf2_msgs/TFMessage on "tf_topic".
    "ee_pose": "/lam/ee_pose",
    "ee_tf": None,                          # {"parent": "world", "child": "tcp"}
    "tf_topic": "/tf",
    "hand_joints": "/lam/hand/joint_states",  # sensor_msgs/JointState, every joint in its order
    "tactile": "/lam/hand/tactile",          # std_msgs/Float64MultiArray, N per pad (optional)
    "wrench": "/lam/wrist/wrench",           # geometry_msgs/WrenchStamped, world frame (optional)
    # geometry_msgs/PoseArray, the objects in the order of "objects"; or, when "object_tf" is
    # set, each object's frame from its parent in tf: {"parent": "world", "frames": {"cup": "cup"}}
    "object_poses": "/lam/objects",
    "object_tf": None,
    "objects": [],                           # the objects' names, in the PoseArray's order
    "sizes": {},                             # name -> [x, y, z] full extents, m, in the object's axes
    "rate": 100.0,                           # Hz
    "grasp_threshold": 0.5,                  # N: the hand holds when every finger's mean pad force is above
    "fingers": 3,                            # the pads, in order, are this many fingers' in equal groups
    "grasp_confirm": 0.1,                    # s: a grasp or a release counts once it has lasted this long
    "contact_threshold": 3.0,                # N: |force z| above which the hand touches down
    "touch": 0.01,                           # m: two objects closer than this touch
    "hand_reach": 0.03,                      # m: a holding hand touches an object this near its grasp centre
}


class BagError(Exception):
    pass


def stamp(msg, t):
    header = getattr(msg, "header", None)
    if header is not None and (header.stamp.secs or header.stamp.nsecs):
        return header.stamp.to_sec()
    return t.to_sec()


def yaw_of(q):
    return math.atan2(2.0 * (q[0] * q[3] + q[1] * q[2]), 1.0 - 2.0 * (q[2] * q[2] + q[3] * q[3]))


class Stream:
    """Samples of one topic, in time order; `at(t)` the latest at or before t."""

    def __init__(self):
        self.t, self.values, self.k = [], [], 0

    def add(self, t, value):
        self.t.append(t)
        self.values.append(value)

    def sort(self):
        order = sorted(range(len(self.t)), key=lambda i: self.t[i])
        self.t = [self.t[i] for i in order]
        self.values = [self.values[i] for i in order]

    def at(self, t):
        while self.k + 1 < len(self.t) and self.t[self.k + 1] <= t:
            self.k += 1
        return self.values[self.k]


def pose_of(p):
    return ((p.position.x, p.position.y, p.position.z),
            (p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z))


def transform_of(tr):
    return ((tr.translation.x, tr.translation.y, tr.translation.z),
            (tr.rotation.w, tr.rotation.x, tr.rotation.y, tr.rotation.z))


def read(bag_path, m):
    import rosbag  # Debian's python3-rosbag
    try:
        bag = rosbag.Bag(bag_path)
    except Exception as e:  # rosbag raises its own and IOError kinds
        raise BagError("cannot be read as a ROS 1 bag: %s" % e)
    ee, joints, tactile, wrench, objects = Stream(), Stream(), Stream(), Stream(), {}
    names = list(m["objects"])
    joint_names = []
    with bag:
        topics = bag.get_type_and_topic_info().topics
        wanted = [m["hand_joints"], m["tactile"], m["wrench"]]
        wanted += [m["tf_topic"]] if (m["ee_tf"] or m["object_tf"]) else []
        wanted += [] if m["ee_tf"] else [m["ee_pose"]]
        wanted += [] if m["object_tf"] else [m["object_poses"]]
        if not any(t in topics for t in wanted):
            raise BagError("none of the mapped topics (%s) is in the bag; it has %s" %
                           (", ".join(wanted), ", ".join(sorted(topics)) or "no topic"))
        tf_frames = {}
        if m["object_tf"]:
            tf_frames = {frame: name for name, frame in m["object_tf"]["frames"].items()}
            names = list(m["object_tf"]["frames"].keys())
        for topic, msg, t in bag.read_messages(topics=wanted):
            if topic == m["tf_topic"] and (m["ee_tf"] or m["object_tf"]):
                for tr in msg.transforms:
                    when = tr.header.stamp.to_sec() or t.to_sec()
                    if m["ee_tf"] and tr.header.frame_id == m["ee_tf"]["parent"] and tr.child_frame_id == m["ee_tf"]["child"]:
                        ee.add(when, transform_of(tr.transform))
                    if m["object_tf"] and tr.header.frame_id == m["object_tf"]["parent"] and tr.child_frame_id in tf_frames:
                        objects.setdefault(tf_frames[tr.child_frame_id], Stream()).add(when, transform_of(tr.transform))
            elif topic == m["ee_pose"]:
                ee.add(stamp(msg, t), pose_of(msg.pose))
            elif topic == m["hand_joints"]:
                if not joint_names:
                    joint_names = list(msg.name)
                by_name = dict(zip(msg.name, msg.position))
                joints.add(stamp(msg, t), [by_name.get(n, float("nan")) for n in joint_names] if msg.name else list(msg.position))
            elif topic == m["tactile"]:
                tactile.add(t.to_sec(), list(msg.data))
            elif topic == m["wrench"]:
                f = msg.wrench.force
                wrench.add(stamp(msg, t), (f.x, f.y, f.z))
            elif topic == m["object_poses"]:
                if len(msg.poses) != len(names):
                    raise BagError("%s has %d poses, the mapping names %d objects (\"objects\")" %
                                   (topic, len(msg.poses), len(names)))
                for name, p in zip(names, msg.poses):
                    objects.setdefault(name, Stream()).add(stamp(msg, t), pose_of(p))
    if not ee.t:
        raise BagError("no end-effector pose: no message on %s" %
                       ("tf %s -> %s" % (m["ee_tf"]["parent"], m["ee_tf"]["child"]) if m["ee_tf"] else m["ee_pose"]))
    if not joints.t:
        raise BagError("no hand joints: no message on %s" % m["hand_joints"])
    if not names:
        raise BagError("the mapping names no object (\"objects\", or \"object_tf\" frames): nothing to relate")
    for name in names:
        if name not in objects:
            raise BagError("no pose of object %s" % name)
        if name not in m["sizes"]:
            raise BagError("the mapping gives no size of object %s (\"sizes\"): its relations cannot be computed" % name)
    for s in [ee, joints, tactile, wrench] + list(objects.values()):
        s.sort()
    return ee, joints, tactile, wrench, [(n, objects[n]) for n in names]


def separation(a, b):
    """How far apart two boxes (position, yaw, full extents) are, m (<= 0 where they overlap): the
    largest gap along the separating axes of their footprints, each turned by its yaw, and z."""
    (pa, ya, sa), (pb, yb, sb) = a, b
    gaps = [abs(pa[2] - pb[2]) - (sa[2] + sb[2]) / 2.0]
    corners = []
    for (p, yaw, s) in (a, b):
        c, d = math.cos(yaw), math.sin(yaw)
        corners.append([(p[0] + c * dx - d * dy, p[1] + d * dx + c * dy)
                        for dx in (-s[0] / 2, s[0] / 2) for dy in (-s[1] / 2, s[1] / 2)])
    for yaw in (ya, yb):
        for axis in ((math.cos(yaw), math.sin(yaw)), (-math.sin(yaw), math.cos(yaw))):
            pr = [[x * axis[0] + y * axis[1] for x, y in cs] for cs in corners]
            gaps.append(max(min(pr[1]) - max(pr[0]), min(pr[0]) - max(pr[1])))
    return max(gaps)


def holds(pads, m):
    """The grasped sensor of lam (thesis 2.1.2.2): every finger presses, its pads' mean force above
    the threshold; one finger left touching after a release is no grasp."""
    fingers = int(m["fingers"])
    if not pads or fingers < 1 or len(pads) % fingers:
        return False
    per = len(pads) // fingers
    return all(sum(pads[f * per:(f + 1) * per]) / per > m["grasp_threshold"] for f in range(fingers))


def write(out_path, ee, joints, tactile, wrench, objects, m):
    t0 = max([ee.t[0], joints.t[0]] + [s.t[0] for _, s in objects])
    t1 = max([ee.t[-1], joints.t[-1]] + [s.t[-1] for _, s in objects])
    if t1 <= t0:
        raise BagError("the mapped topics overlap in no time: nothing to sample")
    q_count = len(joints.values[0])
    pads = len(tactile.values[0]) if tactile.t else 0
    names = [n for n, _ in objects]
    pairs = [("hand", n) for n in names] + [(a, b) for i, a in enumerate(names) for b in names[i + 1:]]
    pairs = [(a, b) if a == "hand" else tuple(sorted((a, b))) for a, b in pairs]
    header = ["t", "ee_x", "ee_y", "ee_z", "ee_qw", "ee_qx", "ee_qy", "ee_qz"]
    header += ["hand_q%d" % i for i in range(q_count)] + ["tactile_%d" % i for i in range(pads)]
    header += ["grasped", "force_x", "force_y", "force_z", "contact_z"]
    for n in names:
        header += ["obj_%s_x" % n, "obj_%s_y" % n, "obj_%s_z" % n, "obj_%s_yaw" % n]
    header += ["rel_%s__%s" % p for p in pairs]
    # After the relations, as trace.csv has it: each object's top, its box turned about z only.
    header += ["top_%s" % n for n in names]
    step = 1.0 / float(m["rate"])
    with open(out_path, "w") as out:
        out.write(",".join(header) + "\n")
        n = int((t1 - t0) / step) + 1
        grasped, since = False, None
        for k in range(n):
            t = t0 + k * step
            (p, q) = ee.at(t)
            qs = joints.at(t)
            pad = tactile.at(t) if tactile.t and tactile.t[0] <= t else [0.0] * pads
            force = wrench.at(t) if wrench.t and wrench.t[0] <= t else (0.0, 0.0, 0.0)
            # As lam's sensor confirms a grasp: a change stands once it has lasted a while (a
            # finger knocked for a few milliseconds is no release).
            felt = holds(pad, m)
            if felt != grasped:
                since = t if since is None else since
                if t - since >= m["grasp_confirm"]:
                    grasped, since = felt, None
            else:
                since = None
            row = ["%.3f" % (t - t0)] + ["%.6g" % v for v in p + q] + ["%.6g" % v for v in qs]
            row += ["%.6g" % v for v in pad] + ["1" if grasped else "0"] + ["%.6g" % v for v in force]
            row += ["1" if abs(force[2]) > m["contact_threshold"] else "0"]
            boxes = {}
            for name, s in objects:
                op, oq = s.at(t)
                boxes[name] = (op, yaw_of(oq), m["sizes"][name])
                row += ["%.6g" % v for v in op] + ["%.6g" % boxes[name][1]]
            for a, b in pairs:
                if a == "hand":
                    # The hand touches what it holds: what its grasp centre is at while the pads
                    # say it grasps (a bag says nothing of the fingers' shape, so a push with an
                    # open hand is not seen).
                    touching = grasped and separation((p, 0.0, (0.0, 0.0, 0.0)), boxes[b]) < m["hand_reach"]
                else:
                    touching = separation(boxes[a], boxes[b]) < m["touch"]
                row.append("T" if touching else "N")
            row += ["%.6g" % (boxes[n][0][2] + boxes[n][2][2] / 2.0) for n in names]
            out.write(",".join(row) + "\n")


def main(argv):
    if len(argv) not in (3, 4):
        sys.stderr.write("usage: lam_bag_to_recording.py BAG OUT.csv [MAPPING.json]\n")
        return 2
    bag_path, out_path = argv[1], argv[2]
    m = dict(DEFAULTS)
    if len(argv) == 4:
        try:
            with open(argv[3]) as f:
                given = json.load(f)
        except (OSError, ValueError) as e:
            sys.stderr.write("%s: %s\n" % (argv[3], e))
            return 2
        unknown = sorted(set(given) - set(DEFAULTS))
        if unknown:
            sys.stderr.write("%s: unknown key %s (the keys: %s)\n" % (argv[3], unknown[0], ", ".join(sorted(DEFAULTS))))
            return 2
        m.update(given)
    try:
        write(out_path, *read(bag_path, m), m)
    except BagError as e:
        sys.stderr.write("%s: %s\n" % (bag_path, e))
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
