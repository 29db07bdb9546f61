#!/usr/bin/python3
"""Writes a ROS 1 bag from a lam run's trace.csv with Debian's python3-rosbag, on the topics of
lam_bag_to_recording.py's defaults (or, with --tf, the poses as tf frames): the end effector
(PoseStamped), the hand joints (JointState), the pads (Float64MultiArray), the wrist
(WrenchStamped) and the objects (PoseArray, in the order given). No relation goes in: a bag has
none. For the ROS test of lamrun learn (tests/tools/lamrun_bag_test.sh).

    trace_to_bag.py TRACE.csv OUT.bag OBJECT... [--tf]
"""

import csv
import math
import sys

import rosbag
import rospy
from geometry_msgs.msg import Pose, PoseArray, PoseStamped, TransformStamped, WrenchStamped
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray
from tf2_msgs.msg import TFMessage


def main(argv):
    tf = "--tf" in argv
    args = [a for a in argv[1:] if a != "--tf"]
    trace, out, objects = args[0], args[1], args[2:]
    with open(trace) as f, rosbag.Bag(out, "w") as bag:
        rows = csv.DictReader(f)
        joints = None
        for row in rows:
            t = rospy.Time.from_sec(1000.0 + float(row["t"]))  # a bag's clock is not zero
            if joints is None:
                joints = sorted((k for k in row if k.startswith("hand_q")), key=lambda k: int(k[6:]))
                pads = sorted((k for k in row if k.startswith("tactile_")), key=lambda k: int(k[8:]))
            poses = {"tcp": ([float(row["ee_" + a]) for a in "xyz"], [float(row["ee_q" + a]) for a in "wxyz"])}
            for name in objects:
                yaw = float(row["obj_%s_yaw" % name])
                poses[name] = ([float(row["obj_%s_%s" % (name, a)]) for a in "xyz"],
                               [math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)])
            if tf:
                msg = TFMessage()
                for frame, (p, q) in poses.items():
                    tr = TransformStamped()
                    tr.header.stamp, tr.header.frame_id, tr.child_frame_id = t, "world", frame
                    tr.transform.translation.x, tr.transform.translation.y, tr.transform.translation.z = p
                    tr.transform.rotation.w, tr.transform.rotation.x, tr.transform.rotation.y, tr.transform.rotation.z = q
                    msg.transforms.append(tr)
                bag.write("/tf", msg, t)
            else:
                ee = PoseStamped()
                ee.header.stamp, ee.header.frame_id = t, "world"
                p, q = poses["tcp"]
                ee.pose.position.x, ee.pose.position.y, ee.pose.position.z = p
                ee.pose.orientation.w, ee.pose.orientation.x, ee.pose.orientation.y, ee.pose.orientation.z = q
                bag.write("/lam/ee_pose", ee, t)
                arr = PoseArray()
                arr.header.stamp, arr.header.frame_id = t, "world"
                for name in objects:
                    pose = Pose()
                    p, q = poses[name]
                    pose.position.x, pose.position.y, pose.position.z = p
                    pose.orientation.w, pose.orientation.x, pose.orientation.y, pose.orientation.z = q
                    arr.poses.append(pose)
                bag.write("/lam/objects", arr, t)
            js = JointState()
            js.header.stamp = t
            js.name = joints
            js.position = [float(row[j]) for j in joints]
            bag.write("/lam/hand/joint_states", js, t)
            bag.write("/lam/hand/tactile", Float64MultiArray(data=[float(row[p] or 0) for p in pads]), t)
            w = WrenchStamped()
            w.header.stamp = t
            w.wrench.force.x, w.wrench.force.y, w.wrench.force.z = (float(row["force_" + a]) for a in "xyz")
            bag.write("/lam/wrist/wrench", w, t)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
