#!/usr/bin/env python3
"""a run's report.html in a real browser: debian's headless chromium driven by chromedriver
(w3c webdriver over http, python's standard library). opened by file://, the page must log no
console error, load every image, give the video the scenario's duration, show summary.json's
expectation rows, and move the video with the time cursor; a study's report links every
point's run. the screenshot is kept as the test's output. where chromium cannot start: one
line `skipped: ...` and exit 77 (ctest's SKIP_RETURN_CODE).

  report_browser_test.py HBAL SOURCE_DIR OUTPUT_DIR
"""
import base64
import json
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request

HBAL, SOURCE, OUTPUT = sys.argv[1:4]
CHROMIUM, DRIVER = shutil.which("chromium"), shutil.which("chromedriver")
failures = []


def check(what, condition, detail=""):
    print(("ok   " if condition else "FAIL ") + what + (f" ({detail})" if detail else ""))
    if not condition:
        failures.append(what)


def skip(reason):
    print("skipped: " + reason)
    sys.exit(77)


class Browser:
    """a chromedriver session on headless chromium"""

    def __init__(self):
        with socket.socket() as s:
            s.bind(("127.0.0.1", 0))
            self.port = s.getsockname()[1]
        self.driver = subprocess.Popen([DRIVER, f"--port={self.port}"],
                                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        for _ in range(100):
            try:
                self.call("GET", "/status")
                break
            except (urllib.error.URLError, ConnectionError):
                time.sleep(0.1)
        else:
            raise RuntimeError("chromedriver did not answer")
        options = {"binary": CHROMIUM,
                   "args": ["--headless=new", "--no-sandbox", "--disable-gpu",
                            "--disable-dev-shm-usage", "--window-size=1280,2400",
                            "--autoplay-policy=no-user-gesture-required"]}
        caps = {"capabilities": {"alwaysMatch": {"browserName": "chrome",
                                                 "goog:chromeOptions": options,
                                                 "goog:loggingPrefs": {"browser": "ALL"}}}}
        self.session = self.call("POST", "/session", caps)["sessionId"]

    def call(self, method, path, body=None):
        data = None if body is None else json.dumps(body).encode()
        request = urllib.request.Request(f"http://127.0.0.1:{self.port}{path}", data=data,
                                         method=method,
                                         headers={"Content-Type": "application/json"})
        with urllib.request.urlopen(request, timeout=60) as response:
            return json.loads(response.read())["value"]

    def do(self, method, path, body=None):
        return self.call(method, f"/session/{self.session}{path}", body)

    def run(self, script, *args):
        return self.do("POST", "/execute/sync", {"script": script, "args": list(args)})

    def wait(self, script, seconds=20):
        end = time.time() + seconds
        while time.time() < end:
            value = self.run(script)
            if value:
                return value
            time.sleep(0.1)
        return None

    def console_errors(self):
        entries = self.do("POST", "/se/log", {"type": "browser"})
        return [e["message"] for e in entries if e.get("level") == "SEVERE"]

    def close(self):
        try:
            self.do("DELETE", "")
        finally:
            self.driver.terminate()
            self.driver.wait(10)


def main():
    if not CHROMIUM or not DRIVER:
        skip("chromium or chromedriver is not installed (tools/install-deps.sh installs both)")
    work = tempfile.mkdtemp()
    try:
        run_folder = os.path.join(work, "run")
        scenario = os.path.join(SOURCE, "scenarios", "push_trunk_k5_175N.yaml")
        duration = 1.0
        subprocess.run([HBAL, "run", scenario, "--out", run_folder, "--set",
                        f"duration={duration}"], capture_output=True)
        summary = json.load(open(os.path.join(run_folder, "summary.json")))
        try:
            browser = Browser()
        except Exception as error:  # chromium that cannot start here: no display, no sandbox
            skip(f"headless chromium did not start: {error}")
        try:
            check_run_page(browser, run_folder, summary, duration)
            check_study_page(browser, work)
        finally:
            browser.close()
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if failures else 0


def check_run_page(browser, folder, summary, duration):
    browser.do("POST", "/url", {"url": "file://" + os.path.join(folder, "report.html")})
    # the video's metadata: its duration (ffmpeg writes one frame per frame period: within one)
    video_duration = browser.wait("const v = document.getElementById('video');"
                                  "return v && v.readyState >= 1 ? v.duration : null;")
    fps = 30.0
    check("the video's duration is the scenario's, within a frame",
          video_duration is not None and abs(video_duration - duration) <= 1 / fps + 1e-6,
          f"{video_duration} s against {duration} s")
    images = browser.wait("const all = Array.from(document.images);"
                          "return all.every(i => i.complete) ? all.map(i => [i.getAttribute('src'),"
                          " i.naturalWidth]) : null;")
    check(f"every image loaded ({len(images or [])})",
          bool(images) and all(width > 0 for _, width in images),
          ", ".join(f"{src} {width}" for src, width in images or [] if width == 0))
    rows = browser.run("return Array.from(document.querySelectorAll('#expectations tbody tr'))"
                       ".map(r => [r.dataset.name, Number(r.dataset.value),"
                       " Number(r.dataset.limit), r.dataset.passed === 'true']);")
    expected = [[e["name"], e["value"], e["limit"], e["passed"]]
                for e in summary["expectations"]]
    check("the expectation rows are summary.json's", rows == expected, f"{rows} vs {expected}")
    charts = browser.run("return Array.from(document.querySelectorAll('#charts .chart'))"
                         ".map(c => c.querySelectorAll('polyline').length);")
    check("the page drew its three charts from the run's data (q, com, forces)",
          charts is not None and len(charts) == 3 and all(n > 0 for n in charts),
          f"series per chart {charts}")
    # the cursor moves the video: set it as a user drags it, the video seeks there
    browser.run("const c = document.getElementById('cursor'); c.value = 0.5;"
                "c.dispatchEvent(new Event('input'));")
    seeked = browser.wait("const v = document.getElementById('video');"
                          "return !v.seeking && Math.abs(v.currentTime - 0.5) < 0.04 ?"
                          " v.currentTime : null;")
    moved = browser.run("return document.querySelector('.cursor-line').getAttribute('x1');")
    check("the cursor moves the video to its time", seeked is not None, f"currentTime {seeked}")
    check("and the charts' cursor line", moved is not None and float(moved) > 52, f"x {moved}")
    errors = browser.console_errors()
    check("no console error", not errors, "; ".join(errors))
    os.makedirs(OUTPUT, exist_ok=True)
    shot = os.path.join(OUTPUT, "report_browser.png")
    with open(shot, "wb") as f:
        f.write(base64.b64decode(browser.do("GET", "/screenshot")))
    print(f"     screenshot: {shot}")
    # a phone's width (390 css pixels): nothing wider than the screen but what scrolls inside
    browser.do("POST", "/window/rect", {"width": 390, "height": 844})
    widths = browser.wait("const d = document.documentElement;"
                          "return d.clientWidth <= 400 ? [d.scrollWidth, d.clientWidth] : null;")
    check("on a phone's width the page does not scroll sideways",
          widths is not None and widths[0] <= widths[1], f"scroll width {widths}")
    with open(os.path.join(OUTPUT, "report_browser_phone.png"), "wb") as f:
        f.write(base64.b64decode(browser.do("GET", "/screenshot")))
    browser.do("POST", "/window/rect", {"width": 1280, "height": 2400})


def check_study_page(browser, work):
    study = os.path.join(work, "study.yaml")
    with open(study, "w") as f:
        f.write(f"name: browser_study\nscenarios: [{SOURCE}/scenarios/push_trunk_k5_175N.yaml]\n"
                "set: [duration=0.5, solver_check=0]\naxes:\n  - name: force\n"
                "    set: 'pushes.0.force=[{}, 0, 0]'\n    values: [50, 100]\n"
                "record: [fell]\n")
    out = os.path.join(work, "study")
    subprocess.run([HBAL, "study", study, "--out", out, "--jobs", "1", "--quiet"],
                   capture_output=True)
    browser.do("POST", "/url", {"url": "file://" + os.path.join(out, "report.html")})
    links = browser.run("return Array.from(document.querySelectorAll('#points a'))"
                        ".map(a => a.href);")
    check("the study's report links each of its 2 points' run reports",
          len(links or []) == 2 and all(l.endswith("/report.html") and
                                        os.path.exists(l[len("file://"):]) for l in links),
          str(links))
    # sortable: a click on the first header reverses the points
    browser.run("document.querySelector('#points th').click();"
                "document.querySelector('#points th').click();")
    first = browser.run("return document.querySelector('#points tbody td').textContent;")
    check("a second click on a header sorts descending", first == "1", f"first point {first}")
    errors = browser.console_errors()
    check("no console error on the study's page", not errors, "; ".join(errors))


if __name__ == "__main__":
    sys.exit(main())
