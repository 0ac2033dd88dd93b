#!/usr/bin/env python3
"""A person's page in a real browser (docs/controller-protocol.md, net/assets/person.html).

    person_page_test.py --teamtree BIN --out PNG

`teamtree run --serve` on a scenario with a person (alice, kind: human) and a robot; headless
Chromium opens http://127.0.0.1:PORT/people/alice, driven over the DevTools protocol (a
WebSocket of our own to the page target, Runtime.evaluate): the page says "connected", the
behavior asked of alice appears with its Done button, a screenshot goes to PNG, Done is
clicked, and the run must end done with alice credited with her behavior.

Exit 0 passed, 1 failed, 77 skipped (no chromium). Python 3 standard library only.
"""

import argparse
import base64
import hashlib
import json
import os
import shutil
import signal
import socket
import struct
import subprocess
import sys
import tempfile
import time
import urllib.request

SKIP = 77


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    p = s.getsockname()[1]
    s.close()
    return p


def stop_processes(procs):
    """Kills what is still running of `procs` (each started in its own process group)."""
    for p in procs:
        if p is not None and p.poll() is None:
            try:
                os.killpg(p.pid, signal.SIGKILL)
            except OSError:
                pass
            p.wait()


def verdict(failures):
    """The exit code of a page test: 1 with the count of failures, else 0."""
    if failures:
        print("%d failure(s)" % len(failures))
        return 1
    print("passed")
    return 0


def wait_for(what, pred, timeout, step=0.05):
    """Polls pred() until it returns something truthy, within timeout; raises otherwise."""
    deadline = time.monotonic() + timeout
    while True:
        v = pred()
        if v:
            return v
        if time.monotonic() >= deadline:
            raise AssertionError("timed out (%.0f s) waiting for %s" % (timeout, what))
        time.sleep(step)


class WebSocket:
    """A minimal RFC 6455 client: masked text frames out, frames in, fragments joined."""

    def __init__(self, url, timeout=10.0):
        assert url.startswith("ws://"), url
        rest = url[5:]
        hostport, _, path = rest.partition("/")
        host, _, port = hostport.partition(":")
        self.sock = socket.create_connection((host, int(port or 80)), timeout=timeout)
        key = base64.b64encode(os.urandom(16)).decode()
        req = ("GET /%s HTTP/1.1\r\nHost: %s\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
               "Sec-WebSocket-Key: %s\r\nSec-WebSocket-Version: 13\r\n\r\n" % (path, hostport, key))
        self.sock.sendall(req.encode())
        self.buf = b""
        while b"\r\n\r\n" not in self.buf:
            chunk = self.sock.recv(65536)
            if not chunk:
                raise ConnectionError("closed during the handshake")
            self.buf += chunk
        head, self.buf = self.buf.split(b"\r\n\r\n", 1)
        if not head.startswith(b"HTTP/1.1 101"):
            raise ConnectionError("handshake refused: %r" % head[:200])
        accept = base64.b64encode(hashlib.sha1((key + "258EAFA5-E914-47DA-95CA-C5AB0DC85B11").encode()).digest())
        if accept.lower() not in head.lower():
            raise ConnectionError("bad Sec-WebSocket-Accept")

    def _need(self, n):
        while len(self.buf) < n:
            chunk = self.sock.recv(1 << 20)
            if not chunk:
                raise ConnectionError("closed")
            self.buf += chunk

    def send(self, text, op=1):
        data = text.encode() if isinstance(text, str) else text
        head = bytes([0x80 | op])
        n = len(data)
        if n < 126:
            head += bytes([0x80 | n])
        elif n < 65536:
            head += bytes([0x80 | 126]) + struct.pack(">H", n)
        else:
            head += bytes([0x80 | 127]) + struct.pack(">Q", n)
        mask = os.urandom(4)
        body = bytes(b ^ mask[i % 4] for i, b in enumerate(data))
        self.sock.sendall(head + mask + body)

    def recv(self):
        msg = b""
        while True:
            self._need(2)
            b0, b1 = self.buf[0], self.buf[1]
            n, at = b1 & 0x7F, 2
            if n == 126:
                self._need(4)
                n, at = struct.unpack(">H", self.buf[2:4])[0], 4
            elif n == 127:
                self._need(10)
                n, at = struct.unpack(">Q", self.buf[2:10])[0], 10
            mask = None
            if b1 & 0x80:
                self._need(at + 4)
                mask, at = self.buf[at:at + 4], at + 4
            self._need(at + n)
            payload, self.buf = self.buf[at:at + n], self.buf[at + n:]
            if mask:
                payload = bytes(b ^ mask[i % 4] for i, b in enumerate(payload))
            op = b0 & 0x0F
            if op == 8:
                raise ConnectionError("closed by the peer")
            if op == 9:
                self.send(payload, op=10)
                continue
            if op in (0, 1, 2):
                msg += payload
                if b0 & 0x80:
                    return msg.decode("utf-8", errors="replace")

    def close(self):
        try:
            self.sock.close()
        except OSError:
            pass


class DevTools:
    """Commands to one page target over its WebSocket; events are skipped."""

    def __init__(self, url):
        self.ws = WebSocket(url, timeout=30.0)
        self.next_id = 0

    def call(self, method, **params):
        self.next_id += 1
        my = self.next_id
        self.ws.send(json.dumps({"id": my, "method": method, "params": params}))
        while True:
            m = json.loads(self.ws.recv())
            if m.get("id") == my:
                if "error" in m:
                    raise RuntimeError("%s: %s" % (method, m["error"]))
                return m.get("result", {})

    def evaluate(self, expression):
        r = self.call("Runtime.evaluate", expression=expression, returnByValue=True)
        if "exceptionDetails" in r:
            return None
        return r.get("result", {}).get("value")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--teamtree", required=True)
    ap.add_argument("--out", required=True, help="where the screenshot goes (PNG)")
    args = ap.parse_args()

    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if not chromium:
        print("SKIP: no chromium on PATH (Debian: apt-get install chromium); the person's page is not tested")
        return SKIP

    tmp = tempfile.mkdtemp(prefix="teamtree-person-")
    port, devtools_port = free_port(), free_port()
    scenario = os.path.join(tmp, "scenario.yaml")
    report_path = os.path.join(tmp, "report.json")
    with open(scenario, "w") as f:
        f.write(
            "scenario: person_page\n"
            "task:\n"
            "  task: welcome_guest\n"
            "  tree: \"greet(guest) THEN tidy\"\n"
            "  behaviors:\n"
            "    greet: {duration: 1, capabilities: [talk], params: {who: null}}\n"
            "    tidy: {duration: 0.5, capabilities: [arm]}\n"
            "robots:\n"
            "  - {id: r1, capabilities: [arm]}\n"
            "  - {id: alice, kind: human, capabilities: [talk]}\n"
            "clock: {kind: real, speed: 1}\n"
            "seed: 1\n")
    run_out = open(os.path.join(tmp, "run.out"), "w+")
    run = subprocess.Popen([args.teamtree, "run", scenario, "--serve", "127.0.0.1:%d" % port,
                            "--wait-controllers", "1", "--stall-timeout", "60", "--json", report_path],
                           stdout=run_out, stderr=subprocess.STDOUT, start_new_session=True)
    browser = None
    failures = []

    def check(cond, what):
        print(("ok    " if cond else "FAIL  ") + what, flush=True)
        if not cond:
            failures.append(what)

    def run_output():
        run_out.flush()
        with open(run_out.name) as f:
            return f.read()

    try:
        wait_for("teamtree run to serve", lambda: "serving controllers on 127.0.0.1:%d" % port in run_output(), 15)
        check("/people/alice" in run_output(), "teamtree run names alice's page")
        browser = subprocess.Popen(
            [chromium, "--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
             "--no-first-run", "--no-default-browser-check", "--window-size=900,1000",
             "--remote-debugging-address=127.0.0.1", "--remote-debugging-port=%d" % devtools_port,
             "--user-data-dir=%s" % os.path.join(tmp, "profile"), "about:blank"],
            stdout=subprocess.DEVNULL, stderr=open(os.path.join(tmp, "chromium.err"), "w"), start_new_session=True)

        def page_target():
            try:
                with urllib.request.urlopen("http://127.0.0.1:%d/json/list" % devtools_port, timeout=2) as r:
                    for t in json.load(r):
                        if t.get("type") == "page" and t.get("webSocketDebuggerUrl"):
                            return t["webSocketDebuggerUrl"]
            except OSError:
                return None
            return None

        target = wait_for("chromium's DevTools page target", page_target, 40, step=0.2)
        dt = DevTools(target)
        dt.call("Page.enable")
        dt.call("Runtime.enable")
        url = "http://127.0.0.1:%d/people/alice" % port
        dt.call("Page.navigate", url=url)
        wait_for("the page to load", lambda: dt.evaluate("document.readyState") == "complete"
                 and "teamtree" in (dt.evaluate("document.title") or ""), 20)
        status = wait_for("#status to say connected",
                          lambda: (dt.evaluate("(document.querySelector('#status')||{}).textContent") or "")
                          .startswith("connected") and "connected", 20)
        check(status == "connected", "the page says connected")
        wait_for("a Done button (button.done[data-run])",
                 lambda: dt.evaluate("!!document.querySelector('button.done[data-run]')"), 20)
        asks = dt.evaluate("document.querySelector('#asks').innerText") or ""
        print("asked of alice:", " | ".join(asks.split("\n")), flush=True)
        check("greet" in asks, "the card names the behavior (greet)")
        check("guest" in asks, "the card shows its params (who: guest)")
        check(bool(dt.evaluate("!!document.querySelector('button.cant[data-run]')")), "a Can't do button is there")
        shot = dt.call("Page.captureScreenshot", format="png")
        os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
        with open(args.out, "wb") as f:
            f.write(base64.b64decode(shot["data"]))
        print("screenshot:", args.out, flush=True)
        dt.evaluate("document.querySelector('button.done[data-run]').click(); true")
        code = run.wait(timeout=30)
        out = run_output()
        check(code == 0, "teamtree run exits 0 (got %s)" % code)
        with open(report_path) as f:
            report = json.load(f)
        check(report.get("outcome") == "done", "the report says done (got %r, %r)" % (report.get("outcome"),
                                                                                   report.get("reason")))
        robots = report.get("robots", {})
        alice = robots.get("alice", {}).get("behaviors", [])
        r1 = robots.get("r1", {}).get("behaviors", [])
        check(alice == ["greet(guest)"], "alice is credited with greet(guest) (got %r)" % alice)
        check(r1 == ["tidy"], "r1 is credited with tidy (got %r)" % r1)
        check(report.get("duplicates") == 0, "no duplicates")
        # After the run the card is gone (the page heard its end or lost the connection).
        if failures:
            print(out)
    except Exception as e:  # a timeout or a broken connection is a failure, with what was seen
        failures.append(repr(e))
        print("FAIL ", repr(e))
        print("--- teamtree run output:\n" + run_output())
    finally:
        stop_processes((browser, run))
        shutil.rmtree(tmp, ignore_errors=True)
    return verdict(failures)


if __name__ == "__main__":
    sys.exit(main())
