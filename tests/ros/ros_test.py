"""End-to-end tests of the stack as its own process over ROS 1 (issue 15),
against the real master the CTest fixture started (scripts/rosmaster-local;
its env file gives ROS_MASTER_URI). Debian's rostopic, rosbag and
python3-rosbag are the clients nobody here wrote.
Usage: ros_test.py BIN_DIR WORK_DIR MASTER_DIR CASE"""
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
REACTIVE = os.path.join(ROOT, "scenarios", "cans_avoided_in_3d.yaml")
VIEWPOINT = os.path.join(ROOT, "scenarios", "families", "viewpoint_small_box_1m2.yaml")

BIN, WORK, MASTER, CASE = sys.argv[1:5]
NODSIM = os.path.join(BIN, "nodsim")
STACK = os.path.join(BIN, "nodsim-stack")


def master_env():
    env = dict(os.environ)
    with open(os.path.join(MASTER, "env")) as f:
        for line in f:
            k, v = line.replace("export ", "").strip().split("=", 1)
            env[k] = v
    return env


ENV = master_env()


def fail(msg):
    sys.exit("FAIL: " + msg)


def run(cmd, expect, timeout=300):
    p = subprocess.run(cmd, capture_output=True, text=True, env=ENV, timeout=timeout)
    if p.returncode not in expect:
        fail("%s exited %d, expected %s\n%s%s" % (" ".join(cmd), p.returncode, expect, p.stdout[-3000:], p.stderr[-3000:]))
    return p


def wait_for_topic_ends(topic, publisher=None, subscriber=None, timeout=20.0):
    """Until the master lists a node whose name contains `publisher` (and one
    containing `subscriber`) on `topic`: ROS drops what is sent before a
    subscriber is connected, and a loaded machine takes seconds to start a
    Python client."""
    import rosgraph
    master = rosgraph.Master("/nodsim_test", master_uri=ENV["ROS_MASTER_URI"])
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        pubs, subs, _ = master.getSystemState()
        have = lambda table, who: who is None or any(t == topic and any(who in n for n in nodes) for t, nodes in table)
        if have(pubs, publisher) and have(subs, subscriber):
            return
        time.sleep(0.1)
    fail("no %s on %s after %.0f s (the master lists publishers %s, subscribers %s)" % (" and ".join(w for w in (publisher, subscriber) if w), topic, timeout, [n for t, n in pubs if t == topic], [n for t, n in subs if t == topic]))


def start_stack(stack_file, extra=()):
    log = open(os.path.join(WORK, "stack_%d.log" % time.monotonic_ns()), "w+")
    p = subprocess.Popen([STACK, "--stack", stack_file] + list(extra), stdout=log, stderr=subprocess.STDOUT, text=True, env=ENV)
    p.log = log
    return p


def stack_output(p, timeout=60):
    p.wait(timeout=timeout)
    p.log.seek(0)
    return p.log.read()


def summary(out):
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def printed_hash(text):
    m = re.search(r"command_hash ([0-9a-f]{16})", text)
    if not m:
        fail("nodsim-stack printed no command hash:\n" + text)
    return m.group(1)


def ros_run(scenario, out, extra=(), stack_extra=()):
    """The stack in its own process, the simulator over ROS: both outputs."""
    stack = start_stack(scenario, stack_extra)
    sim = run([NODSIM, "run", scenario, "--out", out, "--ros", "--threads", "1"] + list(extra), [0, 1])
    return sim, stack_output(stack)


def equivalence(scenario, name, extra=(), stack_file=None):
    """Over ROS in lockstep = in-process through the wire's conversions, bit
    for bit: the state hash, and the command sequence as the base received
    it and as the stack sent it."""
    wire, ros, default = (os.path.join(WORK, name + s) for s in ("_wire", "_ros", "_default"))
    run([NODSIM, "run", scenario, "--out", wire, "--wire", "--threads", "1"] + list(extra), [0, 1])
    run([NODSIM, "run", scenario, "--out", default, "--threads", "2"] + list(extra), [0, 1])
    _, stack_log = ros_run(scenario, ros, extra)
    w, r, d = summary(wire), summary(ros), summary(default)
    for key in ("state_hash", "command_hash", "commands", "sensor_hash", "passed"):
        if w[key] != r[key]:
            fail("%s: %s in-process (wire) %s, over ROS %s" % (name, key, w[key], r[key]))
    if printed_hash(stack_log) != r["command_hash"]:
        fail("%s: the stack sent commands hashing %s, the base received %s" % (name, printed_hash(stack_log), r["command_hash"]))
    if r["commands"] < 100:
        fail("%s: only %d commands: the stack did not drive" % (name, r["commands"]))
    if stack_file:
        # The same stack file on the simulator's in-process drivers (nodsim stack --drivers {sim: ...}): nodsim run's run.
        sim_out = os.path.join(WORK, name + "_sim_drivers")
        drivers = os.path.join(WORK, name + "_sim_drivers.yaml")
        with open(drivers, "w") as f:
            f.write("sim: {scenario: %s, out: %s, threads: 2}\n" % (scenario, sim_out))
        run([NODSIM, "stack", "--stack", stack_file, "--drivers", drivers], [0, 1])
        if summary(sim_out)["state_hash"] != d["state_hash"]:
            fail("%s: nodsim stack on sim drivers gave %s, nodsim run %s" % (name, summary(sim_out)["state_hash"], d["state_hash"]))
    print("%s: wire = ros: state_hash %s, %d commands %s; default in-process state_hash %s (%s)" % (
        name, r["state_hash"], r["commands"], r["command_hash"], d["state_hash"],
        "same" if d["state_hash"] == r["state_hash"] else "differs by the wire's roundings"))


def record_and_replay_one(name, scenario, extra=()):
    """A recorded run replayed into the stack: the same commands, bit for bit."""
    out = os.path.join(WORK, name)
    bag = os.path.join(out, "run.bag")
    os.makedirs(out, exist_ok=True)
    ros_run(scenario, out, ["--record", bag] + list(extra))
    live = summary(out)
    drivers = os.path.join(WORK, name + "_replay.yaml")
    replayed = os.path.join(WORK, name + "_replayed.bag")
    with open(drivers, "w") as f:
        f.write("replay: {bag: %s, record: %s}\n" % (bag, replayed))
    p = run([STACK, "--stack", scenario, "--drivers", drivers], [0])
    if printed_hash(p.stdout) != live["command_hash"] or "%d velocity commands" % live["commands"] not in p.stdout:
        fail("%s: replay gave %s, the live run %d commands hashing %s" % (name, p.stdout.strip(), live["commands"], live["command_hash"]))
    print("%s: replay = live: %d commands, command_hash %s" % (name, live["commands"], live["command_hash"]))
    return bag


def record_and_replay():
    bag = record_and_replay_one("reactive", REACTIVE)
    # The viewpoint stack for 4 s: the stereo frames make 1.5 MB each.
    record_and_replay_one("viewpoint", VIEWPOINT, ["--seed", "1", "--set", "duration=4", "--set", "assertions=[{progress: {min_distance: 0.1}}]"])
    return bag


def rosbag_info(bag):
    """Debian's rosbag reads the recording: standard types, the sensors' rates."""
    p = run(["rosbag", "info", "--yaml", bag], [0])
    info = p.stdout
    for topic, msg_type in (("/scan", "sensor_msgs/LaserScan"), ("/joint_states", "sensor_msgs/JointState"), ("/odom", "nav_msgs/Odometry"),
                            ("/cmd_vel", "geometry_msgs/Twist"), ("/tf", "tf2_msgs/TFMessage"), ("/nodsim/ground_truth", "nav_msgs/Odometry"),
                            ("/nodsim/servo_command", "std_msgs/Float64MultiArray"), ("/nodsim/stack/obstacles", "sensor_msgs/PointCloud2"),
                            ("/nodsim/desired_velocity", "geometry_msgs/TwistStamped")):
        if not re.search(r"topic: %s\s*\n\s*type: %s" % (re.escape(topic), re.escape(msg_type)), info):
            fail("rosbag info shows no %s of type %s:\n%s" % (topic, msg_type, info))
    # Rates: by the counts over the recorded span (12 s of sim time).
    import rosbag  # python3-rosbag: a reader nobody here wrote
    b = rosbag.Bag(bag)
    span = b.get_end_time() - b.get_start_time()
    counts = {t: v.message_count for t, v in b.get_type_and_topic_info().topics.items()}
    for topic, hz in (("/scan", 75.0), ("/odom", 50.0), ("/cmd_vel", 20.0)):
        rate = counts[topic] / span
        if abs(rate - hz) > 0.05 * hz:
            fail("%s at %.1f Hz in the bag, expected %.0f" % (topic, rate, hz))
    last = None
    for _, m, _ in b.read_messages(topics=["/scan"]):
        stamp = m.header.stamp.to_nsec()
        if last is not None and stamp <= last:
            fail("/scan stamps do not increase")
        last = stamp
        sweep = m.time_increment * (len(m.ranges) - 1)
        if not (0.001 < sweep < m.scan_time):
            fail("a scan's beams span %.4f s for a scan_time of %.4f s" % (sweep, m.scan_time))
    print("rosbag info and python3-rosbag: types and rates as expected (%s)" % ", ".join("%s %d" % kv for kv in sorted(counts.items())))


def live_tools():
    """rostopic sees the simulator's topics with their types while it waits for a stack."""
    out = os.path.join(WORK, "tools")
    cfg = os.path.join(WORK, "patient.yaml")
    with open(cfg, "w") as f:
        f.write("connect_timeout_s: 20\n")
    sim = subprocess.Popen([NODSIM, "run", REACTIVE, "--out", out, "--ros", "--ros-config", cfg], env=ENV, stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, text=True)
    try:
        deadline = time.monotonic() + 15
        while True:
            p = subprocess.run(["rostopic", "type", "/scan"], capture_output=True, text=True, env=ENV)
            if p.returncode == 0 or time.monotonic() > deadline:
                break
            time.sleep(0.2)
        for topic, msg_type in (("/scan", "sensor_msgs/LaserScan"), ("/odom", "nav_msgs/Odometry"), ("/clock", "rosgraph_msgs/Clock"),
                                ("/nodsim/lockstep", "std_msgs/Int64MultiArray")):
            got = run(["rostopic", "type", topic], [0]).stdout.strip()
            if got != msg_type:
                fail("rostopic type %s: %s, expected %s" % (topic, got, msg_type))
        subs = run(["rostopic", "info", "/cmd_vel"], [0]).stdout
        if "Subscribers:" not in subs or "nodsim_sim" not in subs:
            fail("rostopic info /cmd_vel does not show the simulator subscribed:\n" + subs)
        print("rostopic: the simulator's topics and types are visible")
    finally:
        sim.kill()
        sim.wait()


def stack_dies():
    """The stack process is killed mid-run: the simulator says so within its
    time-out, exits 4, and what it wrote is kept, the run marked aborted."""
    out = os.path.join(WORK, "stack_dies")
    cfg = os.path.join(WORK, "short_timeout.yaml")
    with open(cfg, "w") as f:
        f.write("timeout_s: 2\n")
    stack = start_stack(VIEWPOINT)
    sim = subprocess.Popen([NODSIM, "run", VIEWPOINT, "--seed", "1", "--out", out, "--ros", "--ros-config", cfg, "--threads", "1"], env=ENV,
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    time.sleep(2.0)
    stack.send_signal(signal.SIGKILL)
    killed = time.monotonic()
    text, _ = sim.communicate(timeout=60)
    took = time.monotonic() - killed
    if sim.returncode != 4:
        fail("the simulator exited %d after its stack died, expected 4:\n%s" % (sim.returncode, text))
    if took > 6:
        fail("the simulator took %.1f s to notice (time-out 2 s)" % took)
    s = summary(out)
    if "has the stack process died" not in s.get("aborted", ""):
        fail("summary.json does not say the run was aborted and why: %r" % s.get("aborted"))
    with open(os.path.join(out, "trajectory.csv")) as f:
        rows = f.read().count("\n")
    if rows < 10 or not os.path.exists(os.path.join(out, "events.log")):
        fail("the run's files were not kept (%d trajectory rows)" % rows)
    print("stack killed: the simulator exited 4 after %.1f s, %d trajectory rows kept: %s" % (took, rows, s["aborted"]))


def simulator_dies():
    """The simulator is killed mid-run: the stack notices the silence within
    its time-out, commands zero velocity, says why, and exits 4."""
    out = os.path.join(WORK, "sim_dies")
    drivers = os.path.join(WORK, "stack_short_timeout.yaml")
    with open(drivers, "w") as f:
        f.write("ros: {timeout_s: 2}\n")
    # A subscriber in this process, registered before the stack starts:
    # rostopic echo waits for the topic in sim time (/use_sim_time is set)
    # and, on a loaded machine, subscribed after the stack had stopped.
    import rospy
    from geometry_msgs.msg import Twist
    os.environ["ROS_MASTER_URI"] = ENV["ROS_MASTER_URI"]
    os.environ["ROS_IP"] = ENV.get("ROS_IP", "127.0.0.1")
    rospy.init_node("nodsim_test_listener", anonymous=True, disable_signals=True)
    seen = []
    rospy.Subscriber("/cmd_vel", Twist, lambda m: seen.append((m.linear.x, m.angular.z)), queue_size=1000)
    stack = start_stack(VIEWPOINT, ["--drivers", drivers])
    wait_for_topic_ends("/cmd_vel", publisher="nodsim_stack", subscriber="nodsim_test_listener")
    time.sleep(0.5)  # the subscriber's connection to the publisher
    sim = subprocess.Popen([NODSIM, "run", VIEWPOINT, "--seed", "1", "--out", out, "--ros", "--threads", "1"], env=ENV,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    time.sleep(2.5)
    sim.send_signal(signal.SIGKILL)
    sim.wait()
    killed = time.monotonic()
    text = stack_output(stack, timeout=30)
    took = time.monotonic() - killed
    time.sleep(0.5)
    rows = list(seen)
    if stack.returncode != 4 or "commanded to stop" not in text:
        fail("nodsim-stack exited %d after the simulator died, expected 4 and why:\n%s" % (stack.returncode, text))
    if took > 6:
        fail("the stack took %.1f s to notice (time-out 2 s)" % took)
    if len(rows) < 5:
        fail("a subscriber saw %d commands on /cmd_vel" % len(rows))
    if rows[-1] != (0.0, 0.0):
        fail("the last command on /cmd_vel is not zero: linear %g, angular %g" % rows[-1])
    moving = sum(1 for v, _ in rows if v != 0.0)
    print("simulator killed: the stack stopped the base after %.1f s (%d commands seen, %d moving, the last zero): %s" % (
        took, len(rows), moving, text.strip().splitlines()[-1]))


def bad_bags(bag):
    """A bag with another type on a topic, and one that ends early: clear errors naming the topic."""
    import rosbag
    from std_msgs.msg import String
    wrong = os.path.join(WORK, "wrong_type.bag")
    short = os.path.join(WORK, "short.bag")
    with rosbag.Bag(bag) as src, rosbag.Bag(wrong, "w") as w, rosbag.Bag(short, "w") as s:
        end = src.get_start_time() + 2.0
        for topic, msg, t in src.read_messages():
            if topic == "/scan":
                w.write(topic, String(data="not a scan"), t)
            else:
                w.write(topic, msg, t)
            if t.to_sec() < end:
                s.write(topic, msg, t)
    for path, pattern in ((wrong, r"/scan: holds std_msgs/String, expected sensor_msgs/LaserScan"),
                          (short, r"the bag ends at t=[12]\.\d+ s before the run's end")):
        drivers = path + ".yaml"
        with open(drivers, "w") as f:
            f.write("replay: {bag: %s}\n" % path)
        p = run([STACK, "--stack", REACTIVE, "--drivers", drivers], [4])
        if not re.search(pattern, p.stderr):
            fail("replaying %s: expected /%s/ in:\n%s" % (path, pattern, p.stderr))
        print("%s: %s" % (os.path.basename(path), p.stderr.strip()))


def free_running():
    """Without the handshake: the simulator keeps to twice real time and
    publishes /clock, the stack ticks on /clock (use_sim_time, as with a real
    robot's drivers) and the task still passes. Not bit for bit: commands
    arrive when they arrive."""
    out = os.path.join(WORK, "free")
    sim_cfg, stack_cfg = os.path.join(WORK, "free_sim.yaml"), os.path.join(WORK, "free_stack.yaml")
    with open(sim_cfg, "w") as f:
        f.write("lockstep: false\npace: 2\n")
    with open(stack_cfg, "w") as f:
        f.write("ros: {lockstep: false}\n")
    stack = start_stack(REACTIVE, ["--drivers", stack_cfg])
    t0 = time.monotonic()
    run([NODSIM, "run", REACTIVE, "--out", out, "--ros", "--ros-config", sim_cfg, "--threads", "1"], [0])
    wall = time.monotonic() - t0
    text = stack_output(stack)
    s = summary(out)
    if stack.returncode != 0 or s["commands"] < 100:
        fail("free-running: the stack exited %d, the base received %d commands:\n%s" % (stack.returncode, s["commands"], text))
    if wall < 12.0 / 2 * 0.9:
        fail("free-running at pace 2 took %.1f s for 12 s of sim time" % wall)
    print("free-running at 2x real time (%.1f s): passed, %d commands, state_hash %s" % (wall, s["commands"], s["state_hash"]))


def watchdog_stops_the_base():
    """Free-running, the stack killed mid-run: nothing waits for it, so the
    base's own watchdog (robot.yaml drive.command_timeout, 2 s of sim time)
    brakes it to a stop, and events.log says when."""
    out = os.path.join(WORK, "watchdog")
    sim_cfg, stack_cfg = os.path.join(WORK, "free_sim.yaml"), os.path.join(WORK, "free_stack.yaml")
    with open(sim_cfg, "w") as f:
        f.write("lockstep: false\npace: 4\n")
    with open(stack_cfg, "w") as f:
        f.write("ros: {lockstep: false}\n")
    stack = start_stack(VIEWPOINT, ["--drivers", stack_cfg])
    sim = subprocess.Popen([NODSIM, "run", VIEWPOINT, "--seed", "1", "--out", out, "--ros", "--ros-config", sim_cfg, "--threads", "1"],
                           env=ENV, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    time.sleep(3.0)
    stack.send_signal(signal.SIGKILL)
    text, _ = sim.communicate(timeout=120)
    if sim.returncode not in (0, 1):
        fail("the simulator exited %d:\n%s" % (sim.returncode, text))
    with open(os.path.join(out, "events.log")) as f:
        events = f.read()
    m = re.search(r"^([0-9.]+)\s.*base: no velocity command", events, re.M)
    if not m:
        fail("events.log does not show the watchdog firing:\n" + events)
    import csv
    with open(os.path.join(out, "trajectory.csv")) as f:
        rows = list(csv.DictReader(f))
    moved = max(abs(float(r["vx_mps"])) for r in rows if float(r["t_s"]) < float(m.group(1)))
    last = rows[-1]
    if moved < 0.05 or abs(float(last["vx_mps"])) > 1e-3 or abs(float(last["wz_radps"])) > 1e-3:
        fail("the base moved at up to %.2f m/s, and at the end %s m/s, %s rad/s" % (moved, last["vx_mps"], last["wz_radps"]))
    print("stack killed while free-running: the watchdog fired at t=%s s of sim time, the base was at rest at the end" % m.group(1))


def wrong_topic_types():
    """A topic of another type (ROS would silently never connect it): both
    sides name it and the type they expected. Topics of this test's own, so
    that no other node's registration of the same name interferes."""
    pubs = [subprocess.Popen(["rostopic", "pub", topic, "std_msgs/String", "data: wrong"], env=ENV, stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL) for topic in ("/wrong/scan", "/wrong/cmd_vel")]
    try:
        deadline = time.monotonic() + 15
        while True:
            listed = subprocess.run(["rostopic", "list"], capture_output=True, text=True, env=ENV).stdout
            if "/wrong/scan" in listed and "/wrong/cmd_vel" in listed:
                break
            if time.monotonic() > deadline:
                fail("rostopic pub did not advertise")
            time.sleep(0.2)
        drivers = os.path.join(WORK, "wrong_scan.yaml")
        with open(drivers, "w") as f:
            f.write("ros: {topics: {scan: /wrong/scan}}\n")
        p = run([STACK, "--stack", REACTIVE, "--drivers", drivers], [4], timeout=60)
        if "/wrong/scan: is advertised as std_msgs/String, expected sensor_msgs/LaserScan" not in p.stderr:
            fail("nodsim-stack with a wrongly typed scan topic:\n" + p.stderr)
        cfg = os.path.join(WORK, "wrong_cmd_vel.yaml")
        with open(cfg, "w") as f:
            f.write("connect_timeout_s: 1\ntopics: {cmd_vel: /wrong/cmd_vel}\n")
        q = run([NODSIM, "run", REACTIVE, "--out", os.path.join(WORK, "sim"), "--ros", "--ros-config", cfg], [4], timeout=60)
        said = q.stdout + q.stderr
        if "/wrong/cmd_vel is advertised as std_msgs/String, expected geometry_msgs/Twist" not in said or "aborted" not in summary(os.path.join(WORK, "sim")):
            fail("nodsim run --ros with a wrongly typed cmd_vel topic:\n" + said)
        print("wrong types: %s | %s" % (p.stderr.strip(), said.splitlines()[1].strip()))
    finally:
        for x in pubs:
            x.kill()
            x.wait()


def no_master():
    env = dict(ENV)
    env["ROS_MASTER_URI"] = "http://127.0.0.1:9"
    p = subprocess.run([NODSIM, "run", REACTIVE, "--out", os.path.join(WORK, "no_master"), "--ros"], capture_output=True, text=True, env=env,
                       timeout=60)
    if p.returncode != 4 or "no ROS master answers at http://127.0.0.1:9" not in p.stderr:
        fail("nodsim run --ros without a master exited %d:\n%s" % (p.returncode, p.stderr))
    p = subprocess.run([STACK, "--stack", REACTIVE], capture_output=True, text=True, env=env, timeout=60)
    if p.returncode != 4 or "no ROS master answers" not in p.stderr:
        fail("nodsim-stack without a master exited %d:\n%s" % (p.returncode, p.stderr))
    print("no master: both sides exit 4 and say where they looked")


def record_replay_tools():
    bag = record_and_replay()
    rosbag_info(bag)
    bad_bags(bag)


CASES = {
    "equivalence_reactive": lambda: equivalence(REACTIVE, "reactive",
                                                stack_file=os.path.join(ROOT, "tests", "fixtures", "ros", "reactive_stack.yaml")),
    "equivalence_viewpoint": lambda: equivalence(VIEWPOINT, "viewpoint", ["--seed", "1"]),
    "record_replay_tools": record_replay_tools,
    "live_tools": live_tools,
    "stack_dies": stack_dies,
    "simulator_dies": simulator_dies,
    "free_running": free_running,
    "watchdog_stops_the_base": watchdog_stops_the_base,
    "wrong_topic_types": wrong_topic_types,
    "no_master": no_master,
}


def main():
    if CASE not in CASES:
        fail("unknown case %s (one of %s)" % (CASE, ", ".join(CASES)))
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    CASES[CASE]()


if __name__ == "__main__":
    main()
