#!/usr/bin/env python3
"""A fake robot controller speaking the teamtree controller protocol (docs/controller-protocol.md).

    fake_robot.py --port P [--host 127.0.0.1] --robot r1 --kinds goto,pick
                  [--speed 1.0] [--fail KIND] [--max-runs N]

It connects over TCP (JSON lines), says hello for ROBOT serving KINDS, and carries out every
`start` by "driving": sleeping in small steps for params.duration (default 0.3 s) / speed,
sending progress on the way, then `succeeded` -- or `failed` when the behavior's base name is
KIND of --fail. A run whose params say "maintain": true is a maintenance behavior: it is
`achieved` right after its start and held until `release` (or `cancel`). `cancel` stops a run
at once (nothing more is sent for it), `pause` / `resume` hold and go on.

It prints one line per event and exits 0 when the server closes the connection (or after
--max-runs runs have ended), 2 when it cannot connect or its hello is refused.
Python 3 standard library only.
"""

import argparse
import json
import socket
import sys
import threading
import time

MAX_LINE = 64 * 1024  # the protocol's bound on a line

_print_lock = threading.Lock()


def say(*parts):
    with _print_lock:
        print(*parts, flush=True)


def compact(obj):
    return json.dumps(obj, separators=(",", ":"), sort_keys=True)


def base_name(behavior):
    """The behavior's base name: `goto` for the leaf `goto(table)`."""
    return str(behavior).split("(", 1)[0].strip()


class Connection:
    """One TCP connection; sending is safe from any thread."""

    def __init__(self, sock):
        self.sock = sock
        self.reader = sock.makefile("rb")
        self._send_lock = threading.Lock()
        self.closed = threading.Event()

    def send(self, msg):
        if self.closed.is_set():
            return False
        data = (json.dumps(msg, separators=(",", ":")) + "\n").encode("utf-8")
        with self._send_lock:
            try:
                self.sock.sendall(data)
                return True
            except OSError:
                self.closed.set()
                return False

    def readline(self):
        """The next line (without its newline), or None at the end of the connection."""
        try:
            line = self.reader.readline(MAX_LINE + 1)
        except OSError:
            return None
        if not line:
            return None
        return line.rstrip(b"\r\n").decode("utf-8", errors="replace")

    def close(self):
        self.closed.set()
        try:
            self.sock.shutdown(socket.SHUT_RDWR)
        except OSError:
            pass
        self.sock.close()


class Run:
    """One attempt of one leaf, carried out by its own thread."""

    STEP = 0.05  # seconds: how often a run looks for cancel / pause

    def __init__(self, robot, msg):
        self.robot = robot
        self.id = str(msg.get("run"))
        self.behavior = str(msg.get("behavior", "?"))
        params = msg.get("params")
        self.params = params if isinstance(params, dict) else {}
        self.stopped = threading.Event()  # cancel, release, connection closed
        self.running = threading.Event()  # cleared while paused
        self.running.set()
        self.why_stopped = None

    def stop(self, why):
        if self.why_stopped is None:
            self.why_stopped = why
        self.stopped.set()
        self.running.set()  # wake a paused run so that it ends

    def _sleep(self, seconds):
        """Sleep SECONDS of running time (pauses do not count); False when stopped."""
        left = seconds
        while left > 0:
            if not self.running.is_set():
                self.running.wait()
            if self.stopped.is_set():
                return False
            step = min(self.STEP, left)
            if self.stopped.wait(step):
                return False
            left -= step
        return not self.stopped.is_set()

    def carry_out(self):
        robot, run, params = self.robot, self.id, self.params
        try:
            if params.get("maintain") is True:
                robot.send({"type": "achieved", "run": run})
                say("achieved", run, self.behavior)
                self.stopped.wait()  # held until release / cancel / disconnect
                return
            duration = params.get("duration", 0.3)
            if not isinstance(duration, (int, float)) or isinstance(duration, bool) or duration < 0:
                duration = 0.3
            duration = duration / robot.speed
            to = params.get("to")
            note = "driving to %s" % to if to is not None else "doing %s" % self.behavior
            steps = max(2, min(10, int(duration / 0.1)))
            for i in range(1, steps + 1):
                if not self._sleep(duration / steps):
                    return
                if i < steps:
                    fraction = round(i / steps, 3)
                    robot.send({"type": "progress", "run": run, "fraction": fraction, "note": note})
                    say("progress", run, "%.2f" % fraction, note)
            if robot.fail is not None and base_name(self.behavior) == robot.fail:
                reason = "fake_robot.py was told to fail %s" % robot.fail
                robot.send({"type": "failed", "run": run, "reason": reason})
                say("failed", run, self.behavior, reason)
            else:
                robot.send({"type": "succeeded", "run": run})
                say("succeeded", run, self.behavior)
        finally:
            robot.ended(self)


class FakeRobot:
    def __init__(self, args):
        self.args = args
        self.speed = args.speed
        self.fail = args.fail
        self.conn = None
        self.runs = {}
        self.lock = threading.Lock()
        self.ended_count = 0

    def send(self, msg):
        return self.conn.send(msg)

    def ended(self, run):
        with self.lock:
            if self.runs.get(run.id) is run:
                del self.runs[run.id]
            self.ended_count += 1
            done = self.args.max_runs is not None and self.ended_count == self.args.max_runs
        if done and not self.conn.closed.is_set():
            say("max-runs reached (%d): closing" % self.args.max_runs)
            self.conn.close()

    def connect(self):
        deadline = time.monotonic() + 10.0
        while True:
            try:
                sock = socket.create_connection((self.args.host, self.args.port), timeout=2.0)
                sock.settimeout(None)
                sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
                return sock
            except OSError as e:
                if time.monotonic() >= deadline:
                    say("cannot connect to %s:%d: %s" % (self.args.host, self.args.port, e))
                    return None
                time.sleep(0.2)

    def main(self):
        sock = self.connect()
        if sock is None:
            return 2
        self.conn = Connection(sock)
        kinds = [k.strip() for k in self.args.kinds.split(",") if k.strip()]
        self.send({"type": "hello", "protocol": 1, "robot": self.args.robot, "kinds": kinds,
                   "name": "fake_robot.py"})
        say("hello", self.args.robot, ",".join(kinds), "to %s:%d" % (self.args.host, self.args.port))
        welcomed = False
        try:
            while True:
                line = self.conn.readline()
                if line is None or self.conn.closed.is_set():
                    break
                if not line.strip():
                    continue
                try:
                    msg = json.loads(line)
                    if not isinstance(msg, dict) or not isinstance(msg.get("type"), str):
                        raise ValueError("not an object with a string type")
                except ValueError as e:
                    say("malformed line ignored (%s): %s" % (e, line[:200]))
                    continue
                if not welcomed:
                    if msg["type"] == "welcome":
                        welcomed = True
                        say("welcome", compact({k: msg.get(k) for k in ("robot", "kinds", "task", "team")}))
                        continue
                    if msg["type"] == "error":
                        say("hello refused:", msg.get("message", line))
                        return 2
                self.handle(msg, line)
        finally:
            with self.lock:
                left = list(self.runs.values())
            for run in left:
                run.stop("connection closed")
            self.conn.close()
        if not welcomed:
            say("the connection closed before a welcome")
            return 2
        say("connection closed")
        return 0

    def handle(self, msg, line):
        kind = msg["type"]
        run_id = msg.get("run")
        if kind == "start":
            if not isinstance(run_id, str):
                say("start without a run ignored:", line[:200])
                return
            run = Run(self, msg)
            with self.lock:
                if run_id in self.runs:
                    say("start of a run already running ignored:", run_id)
                    return
                self.runs[run_id] = run
            say("start", run_id, run.behavior, compact(run.params))
            threading.Thread(target=run.carry_out, name=run_id, daemon=True).start()
        elif kind in ("cancel", "pause", "resume", "release"):
            with self.lock:
                run = self.runs.get(run_id)
            extra = " (%s)" % msg["why"] if kind == "cancel" and msg.get("why") else ""
            if run is None:
                say("%s of unknown run %s ignored%s" % (kind, run_id, extra))
                return
            say(kind, run_id, run.behavior + extra)
            if kind == "cancel":
                run.stop("cancelled")
            elif kind == "release":
                run.stop("released")
            elif kind == "pause":
                run.running.clear()
            else:
                run.running.set()
        elif kind == "error":
            say("error from server:", msg.get("message"), "| line:", msg.get("line"))
        elif kind in ("state", "pong", "welcome"):
            say(kind, compact({k: v for k, v in msg.items() if k != "type"}))
        else:
            say("unknown message ignored:", line[:200])


def parse_args(argv):
    p = argparse.ArgumentParser(description="A fake robot for the teamtree controller protocol.")
    p.add_argument("--host", default="127.0.0.1")
    p.add_argument("--port", type=int, required=True)
    p.add_argument("--robot", required=True, help="the robot id this controller serves")
    p.add_argument("--kinds", required=True, help="comma-separated behavior names, or '*'")
    p.add_argument("--speed", type=float, default=1.0, help="runs take params.duration / SPEED s")
    p.add_argument("--fail", metavar="KIND", help="fail every run of this behavior base name")
    p.add_argument("--max-runs", type=int, metavar="N", help="close and exit 0 after N runs ended")
    args = p.parse_args(argv)
    if args.speed <= 0:
        p.error("--speed must be > 0")
    if args.max_runs is not None and args.max_runs < 1:
        p.error("--max-runs must be >= 1")
    return args


if __name__ == "__main__":
    try:
        sys.exit(FakeRobot(parse_args(sys.argv[1:])).main())
    except KeyboardInterrupt:
        sys.exit(130)
