"""Starts `aclight view REGION --port 0` and reads the URL it prints (shared by the view tests)."""
import re
import signal
import subprocess
import time
import urllib.error
import urllib.request


class ViewServer:
    def __init__(self, cli, region="builtin", extra=()):
        self.proc = subprocess.Popen([cli, "view", region, "--port", "0", *extra],
                                     stderr=subprocess.PIPE, text=True)
        line = self.proc.stderr.readline()
        m = re.search(r"http://127\.0\.0\.1:(\d+)/", line)
        if not m:
            self.proc.kill()
            raise RuntimeError("aclight view printed no URL: " + line)
        self.url = "http://127.0.0.1:%s" % m.group(1)

    def get(self, path):
        """(status, body bytes, content type)"""
        try:
            with urllib.request.urlopen(self.url + path, timeout=60) as r:
                return r.status, r.read(), r.headers.get("Content-Type")
        except urllib.error.HTTPError as e:
            return e.code, e.read(), e.headers.get("Content-Type")

    def stop(self):
        """SIGTERM; returns (exit code, the rest of stderr)."""
        self.proc.send_signal(signal.SIGTERM)
        try:
            rest = self.proc.stderr.read()
            code = self.proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            return None, ""
        return code, rest
