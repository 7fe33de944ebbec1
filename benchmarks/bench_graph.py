"""Benchmark of the node graph (not a test): ``tools/env.sh python benchmarks/bench_graph.py``.

Everything is measured in the same run, on this machine, and reported as ratios:

1. fast-time lockstep steps/s of the graph, beside a bare rclpy ping-pong between two
   processes (the ceiling of any loop that waits for a reply each step); goal >= 0.7.
   Reported for the pilot loop alone (flight_dynamics + maneuver_script) and for the full
   graph (plus six metric nodes and the recorder), with the core's own cost per step
   (headless) to show what is compute and what is transport; also the ping-pong on the
   graph nodes' executor (agility_graph.executor) and the pilot loop on rclpy's
   SingleThreadedExecutor, so that the executor's share is visible. The rounds are
   interleaved and each rate is the best of them (--repeats); what a round trip and a
   step consist of is printed with them;
2. real-time mode at 100 Hz: the step-period jitter (|period - 10 ms|), p50/p99/max;
   goal p99 < 2 ms. The launcher runs the pilot loop at SCHED_FIFO where the process may
   (CAP_SYS_NICE, e.g. root), else at niceness -10, else normally; the flight-dynamics
   log says which;
3. the recorder: messages/s it records from a publisher that sends as fast as reliable
   flow control lets it (each state stamped with its send time, which the recorder logs as
   the state's time), with the count of messages lost (goal 0), beside the raw rate of the
   bag writer alone.

Options: --steps-maneuver NAME (default combat_cycle), --realtime-s SECONDS (default 10),
--recorder-messages N (default 20000), --repeats N (default 2), --json.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import textwrap
import time
from pathlib import Path

PINGPONG = textwrap.dedent("""
    import sys, time, rclpy
    from rclpy.node import Node
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from std_msgs.msg import UInt64
    role, n, how = sys.argv[1], int(sys.argv[2]), sys.argv[3]
    rclpy.init()
    if how == "graph":  # the graph nodes' executor, without the parameter services
        from agility_graph.executor import WaitSetExecutor
        node = Node("bench_" + role, start_parameter_services=False)
        executor = WaitSetExecutor()
        executor.add_node(node)
        spin = executor.spin_once
    else:  # plain rclpy: rclpy.spin_once (the global SingleThreadedExecutor)
        node = Node("bench_" + role)
        spin = lambda timeout_sec: rclpy.spin_once(node, timeout_sec=timeout_sec)
    q = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE)
    out_t, in_t = ("ping", "pong") if role == "a" else ("pong", "ping")
    pub = node.create_publisher(UInt64, out_t, q)
    st = {"k": 0, "t0": 0.0}
    def cb(m):
        if role == "b":
            pub.publish(m)
            return
        st["k"] = m.data + 1
        if m.data == 200:
            st["t0"] = time.perf_counter()
        if st["k"] <= n:
            pub.publish(UInt64(data=st["k"]))
    sub = node.create_subscription(UInt64, in_t, cb, q)
    if role == "a":
        while pub.get_subscription_count() < 1 or sub.get_publisher_count() < 1:
            spin(timeout_sec=0.05)
        for _ in range(20):
            spin(timeout_sec=0.05)
        pub.publish(UInt64(data=0))
        while st["k"] <= n:
            spin(timeout_sec=1.0)
        print((n - 200) / (time.perf_counter() - st["t0"]))
    else:
        try:
            while rclpy.ok():
                spin(timeout_sec=0.5)
        except KeyboardInterrupt:
            pass
""")

BLASTER = textwrap.dedent("""
    import struct, sys, time, rclpy
    from rclpy.duration import Duration
    from rclpy.node import Node
    from rclpy.serialization import serialize_message
    from agility_msgs.msg import AircraftState
    from agility_graph.qos import STATE
    n = int(sys.argv[1])
    rclpy.init()
    node = Node("bench_blaster")
    pub = node.create_publisher(AircraftState, STATE.name, STATE.qos)
    while pub.get_subscription_count() < 1:
        rclpy.spin_once(node, timeout_sec=0.05)
    time.sleep(1.0)
    raw = []
    for k in range(n):
        m = AircraftState(step=k, time_s=k * 0.01, mach=0.4)
        raw.append(bytearray(serialize_message(m)))
    t0 = time.perf_counter()
    for k, data in enumerate(raw):
        # the recorder logs a state at its header stamp: stamp it with the send time
        struct.pack_into("<iI", data, 4, *divmod(time.time_ns(), 1_000_000_000))
        pub.publish(bytes(data))
        if k % 1000 == 999:
            pub.wait_for_all_acked(Duration(seconds=30))
    pub.wait_for_all_acked(Duration(seconds=30))
    print(n / (time.perf_counter() - t0))
""")


def _env() -> dict:
    """An isolated domain, localhost discovery, and the graph's Fast DDS profile."""
    from agility_graph.launcher import FASTDDS_PROFILE

    env = dict(os.environ)
    env.setdefault("ROS_DOMAIN_ID", str(150 + os.getpid() % 50))
    env.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    if "FASTRTPS_DEFAULT_PROFILES_FILE" not in env:
        profile = Path(tempfile.gettempdir()) / f"agility-bench-{os.getpid()}.xml"
        profile.write_text(FASTDDS_PROFILE)
        env["FASTRTPS_DEFAULT_PROFILES_FILE"] = str(profile)
    return env


def pingpong(n: int = 5000, how: str = "rclpy") -> float:
    """Round trips/s of a bare ping-pong between two processes: one UInt64 each way per
    round trip, each taken by one executor round and published back from its callback.
    ``how``: "rclpy" (rclpy.spin_once, a default node: the goal's anchor) or "graph" (the
    graph nodes' executor and node options)."""
    env = _env()
    b = subprocess.Popen([sys.executable, "-c", PINGPONG, "b", "0", how], env=env,
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        out = subprocess.run([sys.executable, "-c", PINGPONG, "a", str(n), how], env=env,
                             capture_output=True, text=True, timeout=300)
        return float(out.stdout.strip().splitlines()[-1])
    finally:
        b.terminate()
        b.wait(timeout=30)


def core_step_s(maneuver: str) -> tuple[float, int]:
    """Seconds per step of the headless core (sim step + outputs + pilot), and the steps."""
    from agility_sim.aircraft import load_aircraft
    from agility_sim.maneuvers import build_maneuver, fly

    man = build_maneuver(maneuver)
    ac = load_aircraft("f99a")
    fly(man, ac, 0.01)  # warm up
    t = time.perf_counter()
    run = fly(man, ac, 0.01)
    steps = int(run.end_step)
    return (time.perf_counter() - t) / steps, steps


def _flight_rate(log_dir: Path) -> tuple[float, int]:
    """Steps/s of the flight: from the flight-dynamics node's start of the maneuver to the
    pilot's end of it (both logged with wall-clock stamps)."""
    def stamp(line: str) -> float:
        return float(re.search(r"\[(\d+\.\d+)\]", line).group(1))

    t0 = next(stamp(x) for x in (log_dir / "flight_dynamics.log").read_text().splitlines()
              if "maneuver 0:" in x)
    end = next(x for x in (log_dir / "maneuver_script.log").read_text().splitlines()
               if "ended at step" in x)
    steps = int(re.search(r"ended at step (\d+)", end).group(1))
    return steps / (stamp(end) - t0), steps


def graph_rate(maneuver: str, full: bool, tmp: Path) -> float:
    from agility_graph.launcher import METRIC_FAMILIES, run_card
    from agility_sim.card import CardEntry

    name = "full" if full else "loop"
    res = run_card([CardEntry(maneuver)], "f99a", tmp / name if full else None,
                   families=METRIC_FAMILIES if full else (), record=full,
                   log_dir=tmp / f"{name}.log")
    if not res.ok:
        raise RuntimeError(f"graph run failed: {res.crashes} {res.missing}")
    return _flight_rate(tmp / f"{name}.log")[0]


def realtime_jitter(seconds: float, full: bool, tmp: Path) -> dict:
    from agility_graph.launcher import METRIC_FAMILIES, run_card
    from agility_sim.card import CardEntry

    name = "rt-full" if full else "rt-loop"
    entry = CardEntry("level_turn", overrides={"duration_s": seconds})
    res = run_card([entry], "f99a", tmp / name if full else None, realtime=True,
                   families=METRIC_FAMILIES if full else (), record=full,
                   log_dir=tmp / f"{name}.log")
    text = (tmp / f"{name}.log" / "flight_dynamics.log").read_text()
    m = re.search(r"realtime: (\d+) periods, (\d+) late commands, jitter p50 (\d+) us, "
                  r"p99 (\d+) us, max (\d+) us", text)
    if not (res.ok and m):
        raise RuntimeError(f"real-time run failed: {res.crashes} {text[-300:]}")
    periods, late, p50, p99, mx = (int(x) for x in m.groups())
    return {"periods": periods, "late_commands": late, "jitter_p50_us": p50,
            "jitter_p99_us": p99, "jitter_max_us": mx}


def recorder_rate(n: int, tmp: Path) -> dict:
    """The recorder node under a publisher that sends n states as fast as it can."""
    from agility_graph.launcher import executable
    from agility_graph.qos import STATE
    from agility_metrics.bag import BagWriter, open_bag

    env = _env()
    bag = tmp / "recorder"
    params = tmp / "recorder.params.yaml"
    params.write_text(json.dumps({"/recorder": {"ros__parameters": {
        "bag": str(bag), "topics": [f"{STATE.name}={STATE.type}"]}}}))
    log = (tmp / "recorder.log").open("w")
    rec = subprocess.Popen([str(executable("agility_graph", "recorder")), "--ros-args",
                            "--params-file", str(params)], env=env, stdout=log,
                           stderr=subprocess.STDOUT)
    try:
        out = subprocess.run([sys.executable, "-c", BLASTER, str(n)], env=env,
                             capture_output=True, text=True, timeout=600)
        publisher_rate = float(out.stdout.strip().splitlines()[-1])
    finally:
        rec.send_signal(2)
        rec.wait(timeout=120)
        log.close()
    b = open_bag(bag)
    t = [m.log_time_ns for m in b.of(STATE.name)]
    recorded = len(t)
    rate = (recorded - 1) / ((t[-1] - t[0]) * 1e-9) if recorded > 1 else 0.0
    # the bag writer alone, in this process, on the same messages
    raw = [m.raw for m in b.of(STATE.name)]
    w = BagWriter(tmp / "writer-only")
    w.add_topic(STATE.name, STATE.type)
    t0 = time.perf_counter()
    for k, data in enumerate(raw):
        w.write(STATE.name, k, data)
    w.close()
    writer_rate = len(raw) / (time.perf_counter() - t0)
    return {"sent": n, "recorded": recorded, "lost": n - recorded,
            "recorder_msgs_per_s": rate, "publisher_msgs_per_s": publisher_rate,
            "writer_only_msgs_per_s": writer_rate}


STEP_TEXT = (
    "per unit of rate: a ping-pong round trip is 2 UInt64 messages (there and back), each "
    "taken in one executor round of its process and published back from the callback; a "
    "lockstep step is flight_dynamics taking the PilotCommand of step k, stepping the core "
    "and publishing AircraftState k+1, then /clock and PoseStamped (every step; nav_msgs/Path "
    "at 1 Hz), and maneuver_script taking that state, running the pilot and publishing the "
    "PilotCommand of step k+1 (ManeuverEvent at phase changes): 2 messages on the critical "
    "path (the same round trip as the ping-pong) plus 2 more, in 2 processes. The full graph "
    "adds 6 metric nodes and the recorder, which take the state (and the recorder every "
    "topic) off the critical path, on the same cores.")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps-maneuver", default="combat_cycle")
    ap.add_argument("--realtime-s", type=float, default=10.0)
    ap.add_argument("--recorder-messages", type=int, default=20000)
    ap.add_argument("--repeats", type=int, default=2,
                    help="fast-time rounds (ping-pongs and lockstep runs, interleaved); "
                         "each rate is the best of them")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    os.environ.update(_env())  # one isolated domain for everything started here
    tmp = Path(tempfile.mkdtemp(prefix="agility-bench-graph-"))
    r: dict = {"machine_cpus": os.cpu_count(), "load_average": os.getloadavg()[0],
               "step": STEP_TEXT}
    step_s, steps = core_step_s(args.steps_maneuver)
    r["core_step_us"] = step_s * 1e6
    r["maneuver"], r["steps"] = args.steps_maneuver, steps
    rounds = []
    for k in range(args.repeats):  # interleaved, so that each rate sees the same load
        one = {"load_average": os.getloadavg()[0],
               "pingpong_round_trips_per_s": pingpong(),
               "pingpong_graph_executor_round_trips_per_s": pingpong(how="graph"),
               "loop_steps_per_s": graph_rate(args.steps_maneuver, False, tmp / f"r{k}"),
               "graph_steps_per_s": graph_rate(args.steps_maneuver, True, tmp / f"r{k}")}
        os.environ["AGILITY_EXECUTOR"] = "rclpy"
        try:
            one["loop_rclpy_executor_steps_per_s"] = graph_rate(args.steps_maneuver, False,
                                                                tmp / f"r{k}-rclpy")
        finally:
            del os.environ["AGILITY_EXECUTOR"]
        rounds.append(one)
    r["rounds"] = rounds
    for key in rounds[0]:
        if key != "load_average":
            r[key] = max(x[key] for x in rounds)
    pp, ppg = r["pingpong_round_trips_per_s"], r["pingpong_graph_executor_round_trips_per_s"]
    ceiling_with_core = 1.0 / (1.0 / pp + step_s)
    r["ratio_loop_vs_pingpong"] = r["loop_steps_per_s"] / pp
    r["ratio_graph_vs_pingpong"] = r["graph_steps_per_s"] / pp
    r["ratio_loop_rclpy_executor_vs_pingpong"] = r["loop_rclpy_executor_steps_per_s"] / pp
    r["ratio_loop_vs_pingpong_graph_executor"] = r["loop_steps_per_s"] / ppg
    r["ratio_graph_vs_pingpong_graph_executor"] = r["graph_steps_per_s"] / ppg
    r["ceiling_with_core_steps_per_s"] = ceiling_with_core
    r["ratio_loop_vs_ceiling_with_core"] = r["loop_steps_per_s"] / ceiling_with_core
    r["realtime_loop"] = realtime_jitter(args.realtime_s, False, tmp)
    r["realtime_graph"] = realtime_jitter(args.realtime_s, True, tmp)
    r["recorder"] = recorder_rate(args.recorder_messages, tmp)
    r["recorder"]["ratio_vs_writer_only"] = (r["recorder"]["recorder_msgs_per_s"]
                                             / r["recorder"]["writer_only_msgs_per_s"])
    if args.json:
        print(json.dumps(r, indent=2))
        return 0
    loads = ", ".join(f"{x['load_average']:.2f}" for x in rounds)
    print(f"machine: {r['machine_cpus']} CPUs, load average {r['load_average']:.2f} "
          f"(rounds: {loads}); best of {args.repeats} interleaved rounds")
    print(textwrap.fill(STEP_TEXT, 96))
    print(f"bare rclpy ping-pong (2 processes, rclpy.spin_once): {pp:,.0f} round trips/s "
          f"({1e6 / pp:.0f} us): the anchor")
    print(f"the same ping-pong with the graph nodes' executor: {ppg:,.0f} round trips/s "
          f"({1e6 / ppg:.0f} us)")
    print(f"core alone ({args.steps_maneuver}, headless): {r['core_step_us']:.0f} us/step")
    print(f"lockstep pilot loop (flight_dynamics + maneuver_script): "
          f"{r['loop_steps_per_s']:,.0f} steps/s = {r['ratio_loop_vs_pingpong']:.2f} of the "
          f"ping-pong (goal 0.7); {r['ratio_loop_vs_pingpong_graph_executor']:.2f} of the "
          f"ping-pong on the same executor; {r['ratio_loop_vs_ceiling_with_core']:.2f} of "
          f"ping-pong + core ({ceiling_with_core:,.0f} steps/s)")
    print(f"  the same loop on rclpy's SingleThreadedExecutor (AGILITY_EXECUTOR=rclpy): "
          f"{r['loop_rclpy_executor_steps_per_s']:,.0f} steps/s = "
          f"{r['ratio_loop_rclpy_executor_vs_pingpong']:.2f} of the ping-pong")
    print(f"lockstep full graph (+6 metric nodes, recorder): {r['graph_steps_per_s']:,.0f} "
          f"steps/s = {r['ratio_graph_vs_pingpong']:.2f} of the ping-pong; "
          f"{r['ratio_graph_vs_pingpong_graph_executor']:.2f} of the ping-pong on the same "
          "executor")
    for key, label in (("realtime_loop", "pilot loop"), ("realtime_graph", "full graph")):
        j = r[key]
        print(f"real time 100 Hz, {label}: jitter p50 {j['jitter_p50_us']} us, p99 "
              f"{j['jitter_p99_us']} us (goal < 2000), max {j['jitter_max_us']} us, "
              f"{j['late_commands']} late commands in {j['periods']} periods")
    c = r["recorder"]
    print(f"recorder: {c['recorder_msgs_per_s']:,.0f} msgs/s recorded, {c['lost']} lost of "
          f"{c['sent']:,} (publisher {c['publisher_msgs_per_s']:,.0f} msgs/s; bag writer "
          f"alone {c['writer_only_msgs_per_s']:,.0f} msgs/s, ratio "
          f"{c['ratio_vs_writer_only']:.2f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
