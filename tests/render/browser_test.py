#!/usr/bin/env python3
"""Browser test of `cagecheck report` (issue 6): opens a generated report in headless Chromium
through ChromeDriver (W3C WebDriver over HTTP, Python's standard library only), moves the
orientation slider with the keyboard as a user would, and checks from the page's DOM and from
screenshots that the slice shown changed and that the verdict is shown; then plays the escape
witness and checks that the object moved; then the same on a page with the escape-energy
section, whose picture must not move.

Usage: browser_test.py CAGECHECK_BINARY DATA_DIR
Exits 77 (ctest: skipped) with a message when Chromium or ChromeDriver is not installed
(Debian packages chromium and chromium-driver; tools/setup.sh installs them)."""
import base64
import json
import os
import shutil
import socket
import struct
import subprocess
import sys
import tempfile
import time
import urllib.request
import zlib

SKIP = 77


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class WebDriver:
    def __init__(self, port):
        self.base = f"http://127.0.0.1:{port}"
        self.session = None

    def call(self, method, path, body=None):
        data = None if body is None else json.dumps(body).encode()
        request = urllib.request.Request(self.base + path, data=data, method=method,
                                         headers={"Content-Type": "application/json"})
        with urllib.request.urlopen(request, timeout=60) as response:
            return json.loads(response.read())["value"]

    def start(self, chromium):
        args = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--window-size=1100,1400"]
        caps = {"capabilities": {"alwaysMatch": {"browserName": "chrome",
                                                 "goog:chromeOptions": {"binary": chromium, "args": args}}}}
        self.session = self.call("POST", "/session", caps)["sessionId"]

    def s(self, path):
        return f"/session/{self.session}{path}"

    def find(self, css):
        value = self.call("POST", self.s("/element"), {"using": "css selector", "value": css})
        return next(iter(value.values()))

    def text(self, element):
        return self.call("GET", self.s(f"/element/{element}/text"))

    def attribute(self, element, name):
        return self.call("GET", self.s(f"/element/{element}/attribute/{name}"))

    def screenshot(self, element):
        return base64.b64decode(self.call("GET", self.s(f"/element/{element}/screenshot")))

    def scroll_to(self, element):
        # The element's top at the window's (Chromium's element screenshot keeps what is in view).
        ref = {"element-6066-11e4-a52e-4f735466cecf": element}
        self.call("POST", self.s("/execute/sync"),
                  {"script": "arguments[0].scrollIntoView(true);", "args": [ref]})


def png_pixels(data):
    """Decodes an 8-bit RGB or RGBA PNG (what Chromium writes) into rows of bytes."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat = 8, b""
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        chunk = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", chunk[:10])
        elif kind == b"IDAT":
            idat += chunk
        pos += 12 + length
    assert depth == 8 and colour in (2, 6), f"unexpected PNG format {depth}/{colour}"
    bpp = 3 if colour == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[x * bpp:x * bpp + 3]) for x in range(width)])
        prev = line
    return rows


def main():
    cli, data = sys.argv[1], sys.argv[2]
    chromium = shutil.which("chromium")
    driver_binary = shutil.which("chromedriver")
    if not chromium or not driver_binary:
        print("SKIPPED: the browser test needs Debian's chromium and chromium-driver "
              "(tools/setup.sh installs them)")
        return SKIP
    failures = []

    def check(condition, what):
        print(("ok:   " if condition else "FAIL: ") + what)
        if not condition:
            failures.append(what)

    work = tempfile.mkdtemp()
    page = os.path.join(work, "report.html")
    scene = os.path.join(data, "examples", "bar-must-rotate-to-escape.yaml")
    well = os.path.join(data, "examples", "square-in-a-well.yaml")
    energy_page = os.path.join(work, "energy.html")
    region_page = os.path.join(work, "region.html")
    code = subprocess.run([cli, "report", scene, "--max-slices", "12", "-o", page]).returncode
    check(code == 1, f"report exits with the verdict's code (1, escapes): {code}")
    port = free_port()
    server = subprocess.Popen([driver_binary, f"--port={port}"], stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL)
    driver = WebDriver(port)
    try:
        for _ in range(100):
            try:
                if driver.call("GET", "/status").get("ready"):
                    break
            except OSError:
                pass
            time.sleep(0.1)
        driver.start(chromium)
        driver.call("POST", driver.s("/url"), {"url": "file://" + page})
        verdict = driver.text(driver.find("#verdict"))
        check(verdict == "escapes", f"the verdict is shown: {verdict!r}")
        slices = driver.find("#slices")
        check(driver.attribute(slices, "data-shown") == "0", "the start slice is shown first")
        label_before = driver.text(driver.find("#slice-label"))
        before = png_pixels(driver.screenshot(slices))
        colours = {p for row in before for p in row}
        check(len(colours) >= 4, f"the slice picture is not blank ({len(colours)} colours)")

        slider = driver.find("#theta-slider")
        driver.call("POST", driver.s(f"/element/{slider}/click"), {})
        driver.call("POST", driver.s(f"/element/{slider}/value"), {"text": "\ue014" * 3})  # ArrowRight
        shown = driver.attribute(slices, "data-shown")
        check(shown not in (None, "0"), f"moving the slider shows another slice (data-shown {shown})")
        label_after = driver.text(driver.find("#slice-label"))
        check(label_after != label_before and label_after.startswith("\u03b8 = "),
              f"the orientation label follows the slider: {label_after!r}")
        after = png_pixels(driver.screenshot(slices))
        changed = sum(1 for ra, rb in zip(before, after) for a, b in zip(ra, rb) if a != b)
        total = len(before) * len(before[0])
        check(changed > total // 100, f"the slice picture changed ({changed} of {total} pixels)")

        obj = driver.find("#object")
        at_start = driver.attribute(obj, "transform")
        driver.call("POST", driver.s(f"/element/{driver.find('#play')}/click"), {})
        time.sleep(1.5)
        moving = driver.attribute(obj, "transform")
        check(moving != at_start, "Play moves the object along the escape witness")
        check(driver.text(driver.find("#play")) == "Pause", "the Play button turns into Pause")
        following = driver.attribute(slices, "data-shown") or ""
        check(following.startswith("w"), f"the slice panel follows the witness (data-shown {following})")
        label_now = driver.text(driver.find("#slice-label"))
        check("witness" in label_now, f"the slice label says it is the witness's orientation: {label_now!r}")
        driver.call("POST", driver.s(f"/element/{driver.find('#play')}/click"), {})
        paused = driver.attribute(obj, "transform")
        time.sleep(0.5)
        check(driver.attribute(obj, "transform") == paused, "Pause stops the animation")

        # A page with the escape-energy section (issue 21): its picture's ids are its own, so
        # Play still moves the world view's object and never the section's.
        code = subprocess.run([cli, "report", well, "--max-slices", "4", "--gravity", "0,-1",
                               "-o", energy_page]).returncode
        check(code == 1, f"report --gravity exits with the verdict's code (1, escapes): {code}")
        driver.call("POST", driver.s("/url"), {"url": "file://" + energy_page})
        obj = driver.find("#object")
        pictured = driver.find("#energy-object")
        at_start, pictured_start = driver.attribute(obj, "transform"), driver.attribute(pictured, "transform")
        driver.call("POST", driver.s(f"/element/{driver.find('#play')}/click"), {})
        time.sleep(1.5)
        check(driver.attribute(obj, "transform") != at_start, "with the energy section, Play moves the object")
        check(driver.attribute(pictured, "transform") == pictured_start,
              "the energy section's picture stays as drawn")

        # A page with a caging region's section (issue 37): the figure is there, drawn (not
        # blank), its cells coloured, and the slider above still works beside it.
        ring = os.path.join(data, "examples", "square-ring-of-four.yaml")
        code = subprocess.run([cli, "report", ring, "--max-slices", "4", "--region", "0",
                               "--region-resolution", "1/8", "-o", region_page]).returncode
        check(code == 0, f"report --region exits with the verdict's code (0, caged): {code}")
        driver.call("POST", driver.s("/url"), {"url": "file://" + region_page})
        figure = driver.find("#region-0 svg")
        facts = driver.text(driver.find("#region-facts-0"))
        check("caged area" in facts and "beyond the default box" in facts,
              f"the region section's facts: {facts[:200]!r}")
        driver.scroll_to(figure)
        shot = png_pixels(driver.screenshot(figure))
        green = sum(1 for row in shot for p in row if p[1] > 180 and p[0] < 170 and p[2] < 170)
        check(green > 20, f"the region's caged cells are drawn green ({green} pixels)")
        slider = driver.find("#theta-slider")
        driver.call("POST", driver.s(f"/element/{slider}/click"), {})
        driver.call("POST", driver.s(f"/element/{slider}/value"), {"text": "\ue014"})
        check(driver.attribute(driver.find("#slices"), "data-shown") not in (None, "0"),
              "with the region section, the slider still moves")
    finally:
        if driver.session:
            try:
                driver.call("DELETE", driver.s(""))
            except OSError:
                pass
        server.terminate()
        server.wait(timeout=10)
        shutil.rmtree(work, ignore_errors=True)
    print(f"browser checks: {len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
