#!/usr/bin/env python3
"""The replay viewer in a real browser (ctest viewer_browser).

Records a short trial with the walker binary, writes its page with `walker view`, opens it in
headless chromium driven over the DevTools protocol (--remote-debugging-pipe: no port, no
network), and checks from screenshots:
  - the page is ready at the time the URL asks (#t=...), and plays on when told to;
  - the 3D canvas is not blank;
  - the robot is drawn where the recording says: each body's recorded position, projected
    through the page's camera, lands on pixels that change when the robot is hidden, while
    the canvas corners do not;
  - two times give different images;
  - no JavaScript error or console error, and no request but the page's own file.
Exit 0 pass, 1 fail, 77 skipped (chromium is not installed). Standard library only.

  browser_test.py --walker build/walker --work /tmp/dir            the test
  browser_test.py --walker build/walker --work /tmp/dir --measure 5 the 60 s page's size and
                                                                    open time (median of 5)
  ... --screenshot docs.png                                         also save a screenshot
"""
import argparse
import base64
import json
import os
import queue
import shutil
import statistics
import struct
import subprocess
import sys
import tempfile
import threading
import time
import zlib

SKIP = 77
WIDTH, HEIGHT = 1280, 800


def find_chromium():
    for name in ("chromium", "chromium-browser"):
        path = shutil.which(name)
        if path:
            return path
    return None


# --- PNG (8-bit RGB / RGBA, not interlaced: what chromium's screenshots are). ----------------
def decode_png(data):
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG")
    pos, idat, width = 8, b"", 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            width, height, depth, color, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or color not in (2, 6) or interlace:
                raise ValueError("unsupported PNG (depth %d, colour type %d, interlace %d)" % (depth, color, interlace))
            bpp = 3 if color == 2 else 4
        elif kind == b"IDAT":
            idat += body
        elif kind == b"IEND":
            break
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        if f == 1:
            for i in range(bpp, stride):
                line[i] = (line[i] + line[i - bpp]) & 255
        elif f == 2:
            for i in range(stride):
                line[i] = (line[i] + prev[i]) & 255
        elif f == 3:
            for i in range(stride):
                left = line[i - bpp] if i >= bpp else 0
                line[i] = (line[i] + ((left + prev[i]) >> 1)) & 255
        elif f == 4:
            for i in range(stride):
                a = line[i - bpp] if i >= bpp else 0
                b = prev[i]
                c = prev[i - bpp] if i >= bpp else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return Image(width, height, bpp, rows)


class Image:
    def __init__(self, width, height, bpp, rows):
        self.width, self.height, self.bpp, self.rows = width, height, bpp, rows

    def rgb(self, x, y):
        r = self.rows[y]
        i = x * self.bpp
        return r[i], r[i + 1], r[i + 2]

    def differs(self, other, x, y, tol=24):
        a, b = self.rgb(x, y), other.rgb(x, y)
        return abs(a[0] - b[0]) + abs(a[1] - b[1]) + abs(a[2] - b[2]) > tol


# --- The DevTools protocol over a pipe (fd 3: commands in, fd 4: replies and events out). ---
class Browser:
    def __init__(self, chromium, profile):
        cmd_r, self.cmd_w = os.pipe()
        self.evt_r, evt_w = os.pipe()

        def child_fds():
            a, b = os.dup(cmd_r), os.dup(evt_w)
            os.dup2(a, 3)
            os.dup2(b, 4)

        args = [chromium, "--headless", "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
                "--disable-background-networking", "--disable-component-update", "--disable-sync", "--no-first-run",
                "--no-default-browser-check", "--disable-extensions", "--mute-audio", "--hide-scrollbars",
                "--user-data-dir=" + profile, "--window-size=%d,%d" % (WIDTH, HEIGHT), "--remote-debugging-pipe",
                "about:blank"]
        self.proc = subprocess.Popen(args, pass_fds=(3, 4), preexec_fn=child_fds, stdin=subprocess.DEVNULL,
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(cmd_r)
        os.close(evt_w)
        self.messages = queue.Queue()
        self.events = []
        self.next_id = 0
        threading.Thread(target=self._read, daemon=True).start()
        target = self.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        self.session = self.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        for domain in ("Runtime", "Log", "Network", "Page"):
            self.send(domain + ".enable", session=self.session)
        self.send("Emulation.setDeviceMetricsOverride",
                  {"width": WIDTH, "height": HEIGHT, "deviceScaleFactor": 1, "mobile": False}, session=self.session)

    def _read(self):
        buf = b""
        while True:
            try:
                chunk = os.read(self.evt_r, 1 << 20)
            except OSError:
                break
            if not chunk:
                break
            buf += chunk
            while b"\0" in buf:
                msg, buf = buf.split(b"\0", 1)
                self.messages.put(json.loads(msg))

    def send(self, method, params=None, session=None, timeout=60):
        self.next_id += 1
        msg = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = session
        os.write(self.cmd_w, json.dumps(msg).encode() + b"\0")
        deadline = time.time() + timeout
        while True:
            m = self.messages.get(timeout=max(0.1, deadline - time.time()))
            if m.get("id") == self.next_id:
                if "error" in m:
                    raise RuntimeError("%s: %s" % (method, m["error"]))
                return m["result"]
            self.events.append(m)

    def evaluate(self, expression):
        r = self.send("Runtime.evaluate", {"expression": expression, "returnByValue": True, "awaitPromise": True},
                      session=self.session)
        if "exceptionDetails" in r:
            raise RuntimeError("page: %s: %s" % (expression, r["exceptionDetails"]))
        return r["result"].get("value")

    def open(self, url, timeout=30):
        t0 = time.time()
        self.send("Page.navigate", {"url": url}, session=self.session)
        while time.time() - t0 < timeout:
            if self.evaluate("window.viewerReady === true || typeof window.viewerError === 'string'"):
                return time.time() - t0
            time.sleep(0.02)
        raise RuntimeError("the page was not ready after %d s" % timeout)

    def screenshot(self, path=None):
        data = base64.b64decode(self.send("Page.captureScreenshot", {"format": "png"}, session=self.session)["data"])
        if path:
            with open(path, "wb") as f:
                f.write(data)
        return decode_png(data)

    def close(self):
        try:
            self.send("Browser.close", timeout=10)
        except Exception:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()


# --- The recording, decoded as the page decodes it. --------------------------------------------
def column(rec, name, frame):
    c = rec["frames"][name]
    w = c["width"]
    return [None if v is None else v * c["scale"] for v in c["data"][frame * w:(frame + 1) * w]]


def project(view, p):
    m = view["matrix"]  # column-major
    x, y, z = p
    cx = m[0] * x + m[4] * y + m[8] * z + m[12]
    cy = m[1] * x + m[5] * y + m[9] * z + m[13]
    cw = m[3] * x + m[7] * y + m[11] * z + m[15]
    c = view["canvas"]
    return (c["left"] + (cx / cw + 1) / 2 * c["width"], c["top"] + (1 - cy / cw) / 2 * c["height"])


class Failures:
    def __init__(self):
        self.items = []

    def check(self, ok, what):
        print(("ok    " if ok else "FAIL  ") + what)
        if not ok:
            self.items.append(what)


def run(cmd):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0:
        raise RuntimeError("%s: exit %d\n%s" % (" ".join(cmd), r.returncode, r.stdout))
    return r.stdout


def page_checks(browser, page, rec, fails, work, screenshot_path):
    times = [v * rec["frames"]["t_s"]["scale"] for v in rec["frames"]["t_s"]["data"]]
    n = len(times)
    i1, i2 = min(n - 1, n // 4), min(n - 1, (3 * n) // 4)
    t1, t2 = times[i1], times[i2]
    url = "file://" + page
    browser.open(url + "#t=%.4f" % t1)
    fails.check(browser.evaluate("window.viewerError === undefined"), "the page reports no error (window.viewerError)")
    fails.check(abs(browser.evaluate("viewer.time()") - t1) < 1e-6, "#t=%.4f puts the page at t = %.4f s" % (t1, t1))
    fails.check(browser.evaluate("viewer.isPlaying()") is False, "a page opened at #t= is paused")
    fails.check(browser.evaluate("viewer.frameCount") == n, "the page holds every frame (%d)" % n)

    bodies = rec["geometry"]["bodies"]
    shots = {}
    for label, frame, t in (("t1", i1, t1), ("t2", i2, t2)):
        browser.evaluate("viewer.seek(%r)" % t)
        view = browser.evaluate("viewer.viewProjection()")
        shown = browser.screenshot(os.path.join(work, "shot_%s.png" % label))
        browser.evaluate("viewer.setRobotVisible(false); viewer.render()")
        hidden = browser.screenshot(os.path.join(work, "shot_%s_hidden.png" % label))
        browser.evaluate("viewer.setRobotVisible(true); viewer.render()")
        shots[label] = (shown, hidden, view)
        c = view["canvas"]
        x0, y0, w, h = int(c["left"]), int(c["top"]), int(c["width"]), int(c["height"])
        # Not blank: many colours and some contrast in the canvas.
        colours, lum = set(), []
        for y in range(y0, y0 + h, 4):
            for x in range(x0, x0 + w, 4):
                r, g, b = shown.rgb(x, y)
                colours.add((r >> 3, g >> 3, b >> 3))
                lum.append(0.3 * r + 0.59 * g + 0.11 * b)
        fails.check(len(colours) >= 64 and statistics.pstdev(lum) >= 8,
                    "%s: the canvas is not blank (%d colours, luminance spread %.1f)" % (label, len(colours), statistics.pstdev(lum)))
        # The robot where the recording says: every body's recorded centre projects onto robot pixels.
        pos = column(rec, "body_position_m", frame)
        hits, missing = 0, []
        for b, body in enumerate(bodies):
            px, py = project(view, pos[3 * b:3 * b + 3])
            ix, iy = int(round(px)), int(round(py))
            inside = x0 + 3 <= ix < x0 + w - 3 and y0 + 3 <= iy < y0 + h - 3
            changed = inside and sum(shown.differs(hidden, x, y) for x in range(ix - 3, ix + 4) for y in range(iy - 3, iy + 4))
            if changed and changed >= 20:
                hits += 1
            else:
                missing.append("%s at (%d, %d)" % (body["name"], ix, iy))
        key = [0] + [rec["geometry"]["feet"][s]["body"] for s in ("left", "right")]
        key_ok = all(bodies[b]["name"] not in " ".join(missing) for b in key)
        fails.check(key_ok and hits >= len(bodies) - 2,
                    "%s: the robot is drawn at its recorded place (%d of %d bodies%s)" %
                    (label, hits, len(bodies), "; not at " + ", ".join(missing) if missing else ""))
        corners = [(x0 + 5, y0 + 5), (x0 + w - 6, y0 + 5), (x0 + 5, y0 + h - 6), (x0 + w - 6, y0 + h - 6)]
        fails.check(not any(shown.differs(hidden, x, y) for x, y in corners),
                    "%s: hiding the robot leaves the canvas corners as they were" % label)
    a, b = shots["t1"][0], shots["t2"][0]
    c = shots["t1"][2]["canvas"]
    changed = sum(a.differs(b, x, y) for y in range(int(c["top"]), int(c["top"] + c["height"]), 2)
                  for x in range(int(c["left"]), int(c["left"] + c["width"]), 2))
    total = (int(c["height"]) // 2) * (int(c["width"]) // 2)
    fails.check(changed > 0.02 * total, "t = %.2f s and t = %.2f s give different images (%.1f %% of the pixels)" %
                (t1, t2, 100.0 * changed / total))
    # It plays.
    browser.evaluate("viewer.seek(%r); viewer.setSpeed(1); viewer.play()" % times[0])
    start, played = time.time(), 0.0
    while played < 0.3 and time.time() - start < 15:  # a loaded machine may draw few frames
        time.sleep(0.1)
        played = browser.evaluate("viewer.time()") - times[0]
    waited = time.time() - start
    browser.evaluate("viewer.pause()")
    fails.check(played >= 0.3, "play() moves the time on (%.2f s of trial in %.2f s)" % (played, waited))
    if screenshot_path:
        browser.evaluate("viewer.seek(%r); viewer.render()" % times[min(n - 1, int(0.9 * n))])
        browser.screenshot(screenshot_path)


def requests_and_errors(events, page):
    """The requests for anything but the page itself, and every error the page or browser logged."""
    own = "file://" + page
    urls = [e["params"]["request"]["url"] for e in events if e.get("method") == "Network.requestWillBeSent"]
    others = [u for u in urls if u.split("#")[0] != own]
    errors = []
    for e in events:
        m, p = e.get("method"), e.get("params", {})
        if m == "Runtime.exceptionThrown":
            errors.append("exception: " + json.dumps(p.get("exceptionDetails", {}).get("exception", {}).get("description", ""))[:300])
        elif m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
            errors.append("console.%s: %s" % (p["type"], json.dumps(p.get("args"))[:300]))
        elif m == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
            errors.append("log: " + p["entry"].get("text", "")[:300])
    return urls, others, errors


def offline_and_clean(browser, page, fails, first_event):
    urls, others, errors = requests_and_errors(browser.events[first_event:], page)
    fails.check(not others and urls, "no request but the page itself (%d requests%s)" %
                (len(urls), ": " + ", ".join(others[:5]) if others else ""))
    fails.check(browser.evaluate("performance.getEntriesByType('resource').length") == 0,
                "the page loaded no resource (Performance API)")
    fails.check(not errors, "no JavaScript error, console error or browser error" + ("; " + "; ".join(errors) if errors else ""))


def sabotage_is_seen(browser, page, fails):
    """The checks above can fail: a copy of the page that throws and reaches for the network."""
    bad = page.replace(".html", "_sabotaged.html")
    with open(page) as f:
        html = f.read()
    html = html.replace("</body>", "<script>fetch('http://127.0.0.1:9/x').catch(() => {}); null.f();</script></body>")
    with open(bad, "w") as f:
        f.write(html)
    first = len(browser.events)
    browser.open("file://" + bad)
    time.sleep(0.5)
    browser.evaluate("1")  # collect the events that came in meanwhile
    urls, others, errors = requests_and_errors(browser.events[first:], bad)
    fails.check(any("exception" in e for e in errors), "(self-check) a page that throws is caught")
    fails.check(bool(others) or any("Content Security Policy" in e or "Refused" in e for e in errors),
                "(self-check) a page that reaches for the network is caught (request or blocked by the page's policy)")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--walker", required=True)
    ap.add_argument("--work", required=True, help="folder for the recording, the page and the screenshots")
    ap.add_argument("--measure", type=int, default=0, help="open the 60 s page this many times and report")
    ap.add_argument("--screenshot", help="save a screenshot of the page here")
    args = ap.parse_args()
    chromium = find_chromium()
    if not chromium:
        print("viewer_browser: skipped, chromium is not installed (apt-get install chromium)")
        return SKIP
    work = os.path.abspath(args.work)
    os.makedirs(work, exist_ok=True)
    fails = Failures()

    if args.measure:
        return measure(args, chromium, work)

    rec_path, page = os.path.join(work, "trial.json"), os.path.join(work, "trial.html")
    run([args.walker, "run", "--speed", "1.1", "--duration_s", "6", "--hip", "--record", rec_path])
    run([args.walker, "view", rec_path, "--out", page])
    with open(rec_path) as f:
        rec = json.load(f)
    profile = tempfile.mkdtemp(prefix="walker-chromium-")
    browser = Browser(chromium, profile)
    try:
        page_checks(browser, page, rec, fails, work, args.screenshot)
        offline_and_clean(browser, page, fails, 0)
        sabotage_is_seen(browser, page, fails)
    finally:
        browser.close()
        shutil.rmtree(profile, ignore_errors=True)
    if fails.items:
        print("%d check(s) failed; screenshots in %s" % (len(fails.items), work))
        return 1
    print("all checks passed; screenshots in %s" % work)
    return 0


def measure(args, chromium, work):
    """The 60 s page: its size, and its open time (navigation start to the first frame drawn,
    the page's own performance.now()) in a fresh browser (cold: the browser's GPU process
    starts with the page) and in a running one (warm: a WebGL page was open before)."""
    page = os.path.join(work, "trial60.html")
    warmup = os.path.join(work, "warmup.html")
    with open(warmup, "w") as f:
        f.write("<!DOCTYPE html><canvas id=c></canvas><script>document.getElementById('c').getContext('webgl');"
                "window.viewerReady = true;</script>")
    print(run([args.walker, "run", "--speed", "1.0", "--duration_s", "60", "--view", page]).strip())
    size = os.path.getsize(page)
    results = {"cold": [], "warm": []}
    frames = 0
    for k in range(args.measure):
        for mode in ("cold", "warm"):
            profile = tempfile.mkdtemp(prefix="walker-chromium-")
            browser = Browser(chromium, profile)
            try:
                if mode == "warm":
                    browser.open("file://" + warmup)
                    time.sleep(1.0)
                browser.open("file://" + page + "#t=30")
                results[mode].append(browser.evaluate("viewer.readyMs"))
                frames = browser.evaluate("viewer.frameCount")
                print("  %s: %s" % (mode, browser.evaluate("JSON.stringify(viewer.timings)")))
            finally:
                browser.close()
                shutil.rmtree(profile, ignore_errors=True)
    print("60 s trial at 50 Hz: %d frames, page %.2f MB (%d bytes)" % (frames, size / 1e6, size))
    for mode, values in results.items():
        print("open to first frame, %s browser: median %.0f ms (runs %s)" %
              (mode, statistics.median(values), ", ".join("%.0f" % v for v in values)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
