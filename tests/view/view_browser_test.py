"""The page of `aclight view` in a real browser (docs/view.md): headless Chromium driven through
the DevTools protocol over --remote-debugging-pipe (no Python packages needed). Loads the page,
drags the time slider with the mouse, checks that the picture changed while dragging, that the
image the page shows is byte for byte /frame for the slider's time, turns the orbit camera by
dragging the picture, and saves a screenshot.
Usage: view_browser_test.py ACLIGHT CHROMIUM TMPDIR SCREENSHOT.png"""
import base64
import json
import os
import subprocess
import sys
import time

from view_server import ViewServer

cli, chromium, tmp, shot = sys.argv[1:5]
os.makedirs(tmp, exist_ok=True)
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


class Browser:
    """Chromium reads commands on fd 3 and writes replies and events on fd 4, NUL-terminated."""

    def __init__(self):
        to_r, self.to_w = os.pipe()
        self.from_r, from_w = os.pipe()

        def fds():
            os.dup2(to_r, 3)
            os.dup2(from_w, 4)

        self.proc = subprocess.Popen(
            [chromium, "--headless=new", "--no-sandbox", "--disable-gpu", "--no-first-run",
             "--disable-extensions", "--remote-debugging-pipe", "--hide-scrollbars",
             "--user-data-dir=" + os.path.join(tmp, "profile"), "about:blank"],
            preexec_fn=fds, pass_fds=(3, 4, to_r, from_w), stdout=subprocess.DEVNULL,
            stderr=open(os.path.join(tmp, "chromium.log"), "w"))
        os.close(to_r)
        os.close(from_w)
        self.buf = b""
        self.next_id = 0
        self.session = None

    def call(self, method, params=None, session=True, timeout=60):
        self.next_id += 1
        msg = {"id": self.next_id, "method": method, "params": params or {}}
        if session and self.session:
            msg["sessionId"] = self.session
        os.write(self.to_w, json.dumps(msg).encode() + b"\0")
        deadline = time.time() + timeout
        while time.time() < deadline:
            while b"\0" not in self.buf:
                chunk = os.read(self.from_r, 1 << 20)
                if not chunk:
                    raise RuntimeError("chromium closed the pipe")
                self.buf += chunk
            raw, self.buf = self.buf.split(b"\0", 1)
            reply = json.loads(raw)
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise RuntimeError("%s: %s" % (method, reply["error"]))
                return reply["result"]
        raise RuntimeError(method + ": no reply")

    def js(self, expression):
        r = self.call("Runtime.evaluate", {"expression": expression, "awaitPromise": True,
                                           "returnByValue": True})
        if "exceptionDetails" in r:
            raise RuntimeError("js: %s" % r["exceptionDetails"])
        return r["result"].get("value")

    def wait(self, expression, timeout=60):
        deadline = time.time() + timeout
        while time.time() < deadline:
            if self.js(expression):
                return True
            time.sleep(0.1)
        return False

    def close(self):
        try:
            self.call("Browser.close", session=False, timeout=10)
        except Exception:
            pass
        try:
            self.proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            self.proc.kill()


SETTLED = ("window.aclightView && aclightView.frames > 0 && aclightView.sky !== null && "
           "aclightView.shownUrl === aclightView.frameUrl")
SHOWN_BYTES = """(async () => {
  const b = new Uint8Array(await (await fetch(document.getElementById('frame').src)).arrayBuffer());
  let s = ''; for (let i = 0; i < b.length; i += 8192) s += String.fromCharCode(...b.subarray(i, i + 8192));
  return btoa(s);
})()"""

server = ViewServer(cli)
browser = Browser()
try:
    target = browser.call("Target.createTarget", {"url": "about:blank"}, session=False)
    browser.session = browser.call("Target.attachToTarget",
                                   {"targetId": target["targetId"], "flatten": True},
                                   session=False)["sessionId"]
    browser.call("Emulation.setDeviceMetricsOverride",
                 {"width": 1700, "height": 1320, "deviceScaleFactor": 1, "mobile": False})
    browser.call("Page.enable")
    browser.call("Page.navigate", {"url": server.url + "/"})
    check(browser.wait(SETTLED), "the page loads and shows a first frame")
    first_url = browser.js("aclightView.shownUrl")
    first = base64.b64decode(browser.js(SHOWN_BYTES))
    frames_before = browser.js("aclightView.frames")
    # Drag the slider's thumb from the middle (t = 0.5) towards the left with the mouse.
    r = browser.js("(() => { const b = document.getElementById('time').getBoundingClientRect();"
                   " return [b.left, b.top, b.width, b.height]; })()")
    x0, y = r[0] + r[2] * 0.5, r[1] + r[3] / 2
    browser.call("Input.dispatchMouseEvent", {"type": "mousePressed", "x": x0, "y": y,
                                              "button": "left", "clickCount": 1})
    for k in range(1, 11):
        browser.call("Input.dispatchMouseEvent", {"type": "mouseMoved", "x": x0 - k * r[2] * 0.03,
                                                  "y": y, "button": "left", "buttons": 1})
        time.sleep(0.3)
    dragging_frames = browser.js("aclightView.frames") - frames_before
    browser.call("Input.dispatchMouseEvent", {"type": "mouseReleased", "x": x0 - r[2] * 0.3,
                                              "y": y, "button": "left", "clickCount": 1})
    t = float(browser.js("document.getElementById('time').value"))
    check(abs(t - 0.2) < 0.03, "the drag moved the slider to t = %.3f (about 0.2)" % t)
    check(dragging_frames >= 1, "the picture updated while dragging (%d frames)" % dragging_frames)
    check(browser.wait(SETTLED), "the page settles on the frame for the slider's time")
    shown_url = browser.js("aclightView.shownUrl")
    shown = base64.b64decode(browser.js(SHOWN_BYTES))
    check(shown_url != first_url, "the frame URL changed (%s)" % shown_url)
    check(shown != first, "the picture changed")
    expected_t = browser.js("String(Number(document.getElementById('base').value) + "
                            "Number(document.getElementById('time').value) * "
                            "aclightView.region.day_length)")
    check("time=" + expected_t.replace("+", "%2B") in shown_url or "time=" + expected_t in shown_url,
          "the shown frame is the slider's time (time=%s)" % expected_t)
    status, body, _ = server.get(shown_url)
    check(status == 200 and body == shown, "the image shown is byte for byte /frame (%d bytes)"
          % len(shown))
    sky_shown = browser.js("document.getElementById('numbers').textContent")
    status, sky_body, _ = server.get("/sky?time=" + expected_t)
    check(sky_shown == sky_body.decode(), "the /sky numbers for that time are shown")
    sky_t = json.loads(sky_body)["t"]
    check(abs(sky_t - t) < 1e-3, "the slider's value is the day fraction (/sky t = %s)" % sky_t)
    check(browser.wait("document.getElementById('curves').naturalWidth > 0"),
          "the day's curves image is shown")
    # Orbit: the view starts where the perspective camera is, then dragging the picture turns it.
    browser.js("(() => { const v = document.getElementById('view'); v.value = 'orbit';"
               " v.dispatchEvent(new Event('change')); })()")
    check(browser.wait(SETTLED + " && aclightView.shownUrl.includes('eye=')"),
          "the orbit view shows a frame from an eye point")
    orbit_url = browser.js("aclightView.shownUrl")
    orbit_first = base64.b64decode(browser.js(SHOWN_BYTES))
    frames_before = browser.js("aclightView.frames")
    r = browser.js("(() => { const b = document.getElementById('frame').getBoundingClientRect();"
                   " return [b.left, b.top, b.width, b.height]; })()")
    x0, y0 = r[0] + r[2] * 0.5, r[1] + r[3] * 0.5
    browser.call("Input.dispatchMouseEvent", {"type": "mousePressed", "x": x0, "y": y0,
                                              "button": "left", "clickCount": 1})
    for k in range(1, 9):
        browser.call("Input.dispatchMouseEvent", {"type": "mouseMoved", "x": x0 + k * 20,
                                                  "y": y0 - k * 4, "button": "left", "buttons": 1})
        time.sleep(0.3)
    orbit_frames = browser.js("aclightView.frames") - frames_before
    browser.call("Input.dispatchMouseEvent", {"type": "mouseReleased", "x": x0 + 160,
                                              "y": y0 - 32, "button": "left", "clickCount": 1})
    check(orbit_frames >= 1, "the picture updated while dragging the orbit (%d frames)"
          % orbit_frames)
    check(browser.wait(SETTLED), "the page settles on the orbit frame")
    turned_url = browser.js("aclightView.shownUrl")
    turned = base64.b64decode(browser.js(SHOWN_BYTES))
    check(turned_url != orbit_url and turned != orbit_first,
          "dragging moved the eye and changed the picture (%s)" % turned_url)
    status, body, _ = server.get(turned_url)
    check(status == 200 and body == turned, "the orbit frame shown is byte for byte /frame")
    browser.js("(() => { const v = document.getElementById('view'); v.value = 'perspective';"
               " v.dispatchEvent(new Event('change')); })()")
    check(browser.wait(SETTLED), "back to the perspective view")
    png = base64.b64decode(browser.call("Page.captureScreenshot", {"format": "png"})["data"])
    os.makedirs(os.path.dirname(os.path.abspath(shot)), exist_ok=True)
    with open(shot, "wb") as f:
        f.write(png)
    check(png[:8] == b"\x89PNG\r\n\x1a\n", "screenshot saved to %s" % shot)
finally:
    browser.close()
    code, _ = server.stop()
check(code == 0, "the server stops on SIGTERM")
print("%d failures" % len(failures))
sys.exit(1 if failures else 0)
