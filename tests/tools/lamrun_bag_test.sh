#!/usr/bin/env bash
# lamrun learn from ROS 1 bags (docs/learning.md, "ROS bags"): a run's trace is written as a bag
# with Debian's python3-rosbag (tests/tools/trace_to_bag.py: poses as PoseStamped and PoseArray,
# or as tf frames; no relation goes in), and lamrun learn, given the bag and a topic mapping,
# finds put_on_top's SEC and roles in it. Bags it cannot learn from are refused with exit 2.
set -u
lamrun=$(realpath "$1")
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

source "$here/expect.sh"

"$lamrun" examples/benchmarks/put_on_top.act --seed 2 --out "$tmp/run" -q || { echo "FAIL the run"; exit 1; }
/usr/bin/python3 "$here/trace_to_bag.py" "$tmp/run/trace.csv" "$tmp/run.bag" cucumber1 board1 table || { echo "FAIL writing the bag"; exit 1; }
/usr/bin/python3 "$here/trace_to_bag.py" "$tmp/run/trace.csv" "$tmp/tf.bag" cucumber1 board1 table --tf || { echo "FAIL writing the tf bag"; exit 1; }
sizes='"sizes": {"cucumber1": [0.22, 0.04, 0.04], "board1": [0.3, 0.2, 0.015], "table": [1.2, 1.2, 0.04]}'
echo "{ \"objects\": [\"cucumber1\", \"board1\", \"table\"], $sizes }" > "$tmp/topics.json"
echo "{ \"ee_tf\": {\"parent\": \"world\", \"child\": \"tcp\"}, \"object_tf\": {\"parent\": \"world\", \"frames\": {\"cucumber1\": \"cucumber1\", \"board1\": \"board1\", \"table\": \"table\"}}, $sizes }" > "$tmp/tf.json"

cd "$tmp" || exit 1
expect bag_learn 0 "its SEC is that of the library's put_on_top" -- "$lamrun" learn run.bag --topics topics.json --name from_bag --truth run
expect bag_roles 0 "roles: +manipulator = hand, main = cucumber1, primary = table, secondary = board1" -- "$lamrun" learn run.bag --topics topics.json --name from_bag
expect bag_primitives 0 "1: hand_preshape, arm_move\(main\) ×2, hand_grasp" -- "$lamrun" learn run.bag --topics topics.json --name from_bag
expect tf_bag_learn 0 "its SEC is that of the library's put_on_top" -- "$lamrun" learn tf.bag --topics tf.json --name from_tf
expect bag_and_csv_together 0 "its SEC is that of the library's put_on_top" -- "$lamrun" learn run.bag run --topics topics.json --name both
expect bag_action_checks 0 "^ok:" -- "$lamrun" check from_bag.act

# Refused, naming the bag and what is wrong.
/usr/bin/python3 - "$tmp/other.bag" <<'PY'
import sys, rosbag, rospy
from std_msgs.msg import String
with rosbag.Bag(sys.argv[1], "w") as bag:
    bag.write("/chatter", String(data="hello"), rospy.Time.from_sec(1.0))
PY
expect refuse_no_mapped_topic 2 "other.bag: none of the mapped topics .* is in the bag; it has /chatter" -- "$lamrun" learn other.bag --topics topics.json --name x
expect refuse_no_objects 2 "run.bag: /lam/objects has 3 poses, the mapping names 0 objects" -- "$lamrun" learn run.bag --name x
echo "{ \"objects\": [\"cucumber1\", \"board1\", \"table\"], \"sizes\": {\"cucumber1\": [0.2, 0.04, 0.04]} }" > nosize.json
expect refuse_no_size 2 "run.bag: the mapping gives no size of object board1" -- "$lamrun" learn run.bag --topics nosize.json --name x
echo '{ "object": [] }' > typo.json
expect refuse_unknown_key 2 "typo.json: unknown key object" -- "$lamrun" learn run.bag --topics typo.json --name x
echo 'not json' > broken.bag
expect refuse_not_a_bag 2 "broken.bag: cannot be read as a ROS 1 bag" -- "$lamrun" learn broken.bag --topics topics.json --name x
expect refuse_missing_topics_file 2 "--topics nowhere.json: no such file" -- "$lamrun" learn run.bag --topics nowhere.json --name x

echo "$((total - failures)) of $total passed"
[[ $failures -eq 0 ]]
