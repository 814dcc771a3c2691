#!/usr/bin/python3
"""The standard tools read every topic the graph publishes (issue 13, item 2).

While echo_topics.test trains through ROS (the planner as a service, so plans are published too), this lists the
topics that sim, planner and agent advertise and runs `rostopic echo -n1` on each: a missing Python message
package (nav_msgs, tf2_msgs, ...) makes that command fail with "Cannot load message class".
"""
import subprocess
import time
import unittest

import rosgraph
import rospy
import rostest
from gcp_msgs.msg import GoalSwitch

GRAPH = {"/sim", "/planner", "/agent"}
# what the three nodes publish in train mode (the test fails when one is missing, so a new topic is added here)
EXPECTED = {"/clock", "/tf", "/map", "/state", "/action", "/goal_switch", "/goal_markers", "/status", "/markers", "/plan",
            "/plan_markers"}


def graph_topics(master):
    publishers = master.getSystemState()[0]
    return {topic for topic, nodes in publishers if GRAPH & set(nodes) and topic not in ("/rosout",)}


class EchoTopics(unittest.TestCase):
    def test_rostopic_echo_every_published_topic(self):
        rospy.init_node("echo_topics")
        # the agent starts once this many nodes listen on goal_switch (echo_topics.test: listeners 1)
        rospy.Subscriber("goal_switch", GoalSwitch, lambda msg: None)
        master = rosgraph.Master(rospy.get_name())
        topics = set()
        deadline = time.time() + 60
        while time.time() < deadline and not EXPECTED <= topics:
            topics = graph_topics(master)
            time.sleep(0.5)
        self.assertEqual(sorted(EXPECTED - topics), [], "topics the graph should publish but does not advertise")
        failures = []
        for topic in sorted(topics):
            try:
                r = subprocess.run(["rostopic", "echo", "-n1", topic], capture_output=True, text=True, timeout=30)
                ok = r.returncode == 0 and r.stdout.strip() != ""
                why = (r.stderr.strip() or r.stdout.strip())[-300:]
            except subprocess.TimeoutExpired:
                ok, why = False, "no message within 30 s"
            print(f"rostopic echo -n1 {topic}: {'ok' if ok else 'FAILED: ' + why}", flush=True)
            if not ok:
                failures.append(f"{topic}: {why}")
        self.assertEqual(failures, [], "rostopic echo -n1 failed")
        print(f"{len(topics)} topics echoed", flush=True)


if __name__ == "__main__":
    rostest.rosrun("gcp_test", "echo_topics", EchoTopics)
