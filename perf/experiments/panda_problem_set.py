#!/usr/bin/python3
"""A Panda problem set in MotionBenchMaker's layout, made procedurally: a
folder per class of sceneNNNN.yaml (a MoveIt PlanningScene) and
requestNNNN.yaml (a MotionPlanRequest with a joint goal), and robot.cfg with
the SRDF's arm group beside them. Each problem has its own scene: the class's
obstacles at random poses and sizes. Start and goal are random joint states
at least MIN_DISTANCE apart; `rsec bench` reports those in collision, which
panda_problem_set.sh then drops.

Usage: panda_problem_set.py OUT [PROBLEMS_PER_CLASS] [SEED]   (from the repository root)
"""
import math
import os
import random
import sys

LIMITS = [(-2.8973, 2.8973), (-1.7628, 1.7628), (-2.8973, 2.8973), (-3.0718, -0.0698),
          (-2.8973, 2.8973), (-0.0175, 3.7525), (-2.8973, 2.8973)]
JOINTS = ["panda_joint%d" % (i + 1) for i in range(7)]
MIN_DISTANCE = 2.0


def box(name, size, position, yaw=0.0):
    q = [0, 0, math.sin(yaw / 2), math.cos(yaw / 2)]
    return ("    - id: %s\n      header: {frame_id: panda_link0}\n      primitives: [{type: box, dimensions: [%.4f, %.4f, %.4f]}]\n"
            "      primitive_poses: [{position: [%.4f, %.4f, %.4f], orientation: [%.6f, %.6f, %.6f, %.6f]}]\n"
            % (name, *size, *position, *q))


def turned(x, y, yaw):
    return x * math.cos(yaw) - y * math.sin(yaw), x * math.sin(yaw) + y * math.cos(yaw)


def table_pick(r):
    """A table in front of the robot with boxes on it."""
    x, h = r.uniform(0.45, 0.6), r.uniform(0.25, 0.45)
    out = [box("table", (0.5, 1.2, 0.04), (x + 0.25, 0, h - 0.02))]
    for i in range(4):
        s = [r.uniform(0.04, 0.12) for _ in range(3)]
        out.append(box("item%d" % i, s, (x + r.uniform(0.05, 0.45), r.uniform(-0.5, 0.5), h + s[2] / 2)))
    return out


def shelf(r):
    """A shelf of three boards facing the robot, turned by a random yaw."""
    yaw, d = r.uniform(-0.6, 0.6), r.uniform(0.55, 0.75)
    width, depth, height = 0.8, 0.35, 1.2
    parts = [("back", (0.02, width, height), (depth, 0, height / 2)),
             ("left", (depth, 0.02, height), (depth / 2, width / 2, height / 2)),
             ("right", (depth, 0.02, height), (depth / 2, -width / 2, height / 2))]
    for i, z in enumerate(sorted(r.uniform(0.1, 1.15) for _ in range(3))):
        parts.append(("board%d" % i, (depth, width, 0.02), (depth / 2, 0, z)))
    out = []
    for name, size, (px, py, pz) in parts:
        cx, cy = turned(d + px - depth / 2, py, yaw)
        out.append(box(name, size, (cx, cy, pz), yaw))
    return out


def cage(r):
    """Bars around the robot and a plate above it."""
    radius, top = r.uniform(0.5, 0.65), r.uniform(0.9, 1.2)
    turn = r.uniform(0, math.pi / 2)
    out = [box("top", (1.4, 1.4, 0.02), (0, 0, top))]
    for i in range(6):
        a = turn + i * math.pi / 3
        out.append(box("bar%d" % i, (0.04, 0.04, top), (radius * math.cos(a), radius * math.sin(a), top / 2)))
    return out


def clutter(r):
    """Boxes scattered around the robot's reach."""
    out = []
    for i in range(10):
        a, d, z = r.uniform(0, 2 * math.pi), r.uniform(0.35, 0.8), r.uniform(0.05, 1.0)
        out.append(box("clutter%d" % i, [r.uniform(0.05, 0.15) for _ in range(3)], (d * math.cos(a), d * math.sin(a), z),
                       r.uniform(0, math.pi)))
    return out


CLASSES = {"table_pick": table_pick, "shelf": shelf, "cage": cage, "clutter": clutter}


def joint_state(r):
    return [r.uniform(lo, hi) for lo, hi in LIMITS]


def request(start, goal):
    lines = ["group_name: panda_arm", "allowed_planning_time: 5", "start_state:", "  joint_state:",
             "    name: [%s]" % ", ".join(JOINTS), "    position: [%s]" % ", ".join("%.5f" % v for v in start),
             "goal_constraints:", "  - joint_constraints:"]
    lines += ["      - {joint_name: %s, position: %.5f}" % (j, v) for j, v in zip(JOINTS, goal)]
    return "\n".join(lines) + "\n"


def main():
    out = sys.argv[1]
    count = int(sys.argv[2]) if len(sys.argv) > 2 else 30
    seed = int(sys.argv[3]) if len(sys.argv) > 3 else 1
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    panda = os.path.join(root, "data", "robots", "panda")
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(panda, "panda.srdf")) as f:
        srdf = f.read().replace("</robot>", '  <group name="panda_arm"><chain base_link="panda_link0" '
                                             'tip_link="panda_link8"/></group>\n</robot>')
    with open(os.path.join(out, "panda.srdf"), "w") as f:
        f.write(srdf)
    with open(os.path.join(out, "robot.cfg"), "w") as f:
        f.write("[problem]\nname=panda\nurdf=%s\nsrdf=panda.srdf\ngroup=panda_arm\n" % os.path.join(panda, "panda.urdf"))
    for name, make in CLASSES.items():
        folder = os.path.join(out, "set", name)
        os.makedirs(folder, exist_ok=True)
        r = random.Random("%s-%d" % (name, seed))
        for n in range(1, count + 1):
            start = joint_state(r)
            goal = joint_state(r)
            while math.dist(start, goal) < MIN_DISTANCE:
                goal = joint_state(r)
            with open(os.path.join(folder, "scene%04d.yaml" % n), "w") as f:
                f.write("name: %s\nworld:\n  collision_objects:\n%s" % (name, "".join(make(r))))
            with open(os.path.join(folder, "request%04d.yaml" % n), "w") as f:
                f.write(request(start, goal))


main()
