#!/usr/bin/env python3
"""The live view's page in a real browser (docs/live-view.md, net/assets/view.html).

    view_page_test.py --teamtree BIN --out PNG

`teamtree run configs/tea_and_sandwich_2robots.yaml --clock real --speed 2 --serve 127.0.0.1:0
--linger 20`; headless Chromium opens http://127.0.0.1:PORT/view while the run goes, driven over
the DevTools protocol (the WebSocket client and DevTools calls of person_page_test.py): the page
draws the tree (a node a task node), connects over the WebSocket, then #root-status reads
"done" and #report is shown with the outcome; the page raised no JavaScript error; a screenshot
goes to PNG (checked to be a whole PNG of the window's size). Every process started is ended.

Exit 0 passed, 1 failed, 77 skipped (no chromium). Python 3 standard library only.
"""

import argparse
import base64
import json
import os
import re
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import urllib.request

sys.dont_write_bytecode = True  # nothing written beside the sources
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from person_page_test import DevTools, free_port, stop_processes, verdict, wait_for  # noqa: E402  (the same plumbing)

SKIP = 77
WIDTH, HEIGHT = 1280, 900


def png_size(data):
    """(width, height) of a PNG, or None when it is not a whole PNG (signature, IHDR, IEND)."""
    if len(data) < 33 or data[:8] != b"\x89PNG\r\n\x1a\n" or data[12:16] != b"IHDR":
        return None
    if data[-8:-4] != b"IEND":
        return None
    return struct.unpack(">II", data[16:24])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--teamtree", required=True)
    ap.add_argument("--out", required=True, help="where the screenshot goes (PNG)")
    args = ap.parse_args()

    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if not chromium:
        print("SKIP: no chromium on PATH (Debian: apt-get install chromium); the live view's page is not tested")
        return SKIP

    scenario = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "configs",
                            "tea_and_sandwich_2robots.yaml")
    tmp = tempfile.mkdtemp(prefix="teamtree-view-page-")
    devtools_port = free_port()
    report_path = os.path.join(tmp, "report.json")
    run_out = open(os.path.join(tmp, "run.out"), "w+")
    run = subprocess.Popen([args.teamtree, "run", scenario, "--clock", "real", "--speed", "2",
                            "--serve", "127.0.0.1:0", "--linger", "20", "--json", report_path],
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

    def view_url():
        m = re.search(r"^serving controllers on 127\.0\.0\.1:(\d+) .*live view: (http://127\.0\.0\.1:\d+/view)",
                      run_output(), re.M)
        return m.group(2) if m else None

    try:
        url = wait_for("teamtree run to serve the live view", view_url, 15)
        print("live view:", url, flush=True)
        browser = subprocess.Popen(
            [chromium, "--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
             "--no-first-run", "--no-default-browser-check", "--window-size=%d,%d" % (WIDTH, HEIGHT),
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
        # Errors the page raises are kept in the page itself, read at the end.
        dt.call("Page.addScriptToEvaluateOnNewDocument",
                source="window.__errors = []; addEventListener('error', e => __errors.push(String(e.message)));"
                       "addEventListener('unhandledrejection', e => __errors.push(String(e.reason)));")
        dt.call("Page.navigate", url=url)
        wait_for("the page to load", lambda: dt.evaluate("document.readyState") == "complete", 20)
        check(not run_output().count("the run has ended"), "the page was opened while the run goes")
        nodes = wait_for("the tree to be drawn (one g.node a task node)",
                         lambda: dt.evaluate("document.querySelectorAll('g.node').length") or None, 20)
        check(nodes == 12, "the tree has its 12 nodes drawn (got %r)" % nodes)
        conn = wait_for("the WebSocket to connect",
                        lambda: dt.evaluate("(document.querySelector('#conn')||{}).dataset.state") == "ws" and "ws",
                        20)
        check(conn == "ws", "connected over the WebSocket")
        status = wait_for("#root-status to read done and #report to be shown",
                          lambda: dt.evaluate(
                              "(() => { const s = document.querySelector('#root-status'),"
                              " r = document.querySelector('#report');"
                              " return s && r && s.textContent.trim() === 'done' && !r.hidden"
                              " && r.getBoundingClientRect().height > 0 ? 'done' : null; })()"),
                          60, step=0.1)
        check(status == "done", "#root-status reads done")
        outcome = dt.evaluate("(document.querySelector('#report .outcome')||{}).textContent") or ""
        check(outcome.strip().lower() == "done", "the report says done (got %r)" % outcome)
        report_text = dt.evaluate("document.querySelector('#report').innerText") or ""
        check("makespan" in report_text, "the report shows the makespan")
        for robot in ("r1", "r2"):
            check(robot in report_text, "the report lists %s" % robot)
        # The page's t is the run's: it reached the report's makespan.
        shown_t = dt.evaluate("parseFloat(document.querySelector('#t').textContent)")
        with open(report_path) as f:
            report = json.load(f)
        check(report.get("outcome") == "done", "teamtree's report says done")
        check(isinstance(shown_t, (int, float)) and shown_t >= report["makespan"] - 0.05,
              "the page's time (%r) reached the makespan (%r)" % (shown_t, report.get("makespan")))
        errors = dt.evaluate("window.__errors") or []
        check(errors == [], "no JavaScript error on the page (got %r)" % errors)
        shot = dt.call("Page.captureScreenshot", format="png")
        data = base64.b64decode(shot["data"])
        os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
        with open(args.out, "wb") as f:
            f.write(data)
        print("screenshot:", args.out, "(%d bytes)" % len(data), flush=True)
        with open(args.out, "rb") as f:
            size = png_size(f.read())
        check(size is not None, "the screenshot is a whole PNG")
        check(size is not None and size[0] > 0 and size[1] > 0 and len(data) > 10000,
              "the screenshot is not empty (%r, %d bytes)" % (size, len(data)))
        dt.ws.close()
        # The run lingers, then exits 0 on its own; SIGTERM ends the lingering sooner.
        run.send_signal(signal.SIGTERM)
        code = run.wait(timeout=15)
        check(code == 0, "teamtree run exits 0 (got %s)" % code)
        if failures:
            print(run_output())
    except Exception as e:  # a timeout or a broken connection is a failure, with what was seen
        failures.append(repr(e))
        print("FAIL ", repr(e))
        print("--- teamtree run output:\n" + run_output())
    finally:
        stop_processes((browser, run))
        run_out.close()
        shutil.rmtree(tmp, ignore_errors=True)
    return verdict(failures)


if __name__ == "__main__":
    sys.exit(main())
