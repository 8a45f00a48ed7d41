"""Starting `neuroloop run --serve` and talking to its page's routes, for the live page's tests and bench."""
import json
import re
import subprocess
import time
import urllib.error
import urllib.request

from conftest import BINARY, REPO

ADDRESS = re.compile(r"serving \S+ live at (http://\S+)/")


class LiveRun:
    """A served run: its process, the page's base URL and its run directory."""

    def __init__(self, scene, out, *args, serve="127.0.0.1:0"):
        self.out = out
        cmd = [BINARY, "run", str(REPO / "scenes" / scene), "--out", str(out), "--overwrite", *args]
        if serve:
            cmd += ["--serve", serve]
        self.proc = subprocess.Popen(cmd, cwd=REPO, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        self.url = None
        if serve:
            line = self.proc.stdout.readline()
            m = ADDRESS.search(line)
            if not m:
                self.proc.kill()
                raise AssertionError(f"no address printed: {line!r} {self.proc.stderr.read()}")
            self.url = m.group(1)

    def get(self, path, client="test"):
        sep = "&" if "?" in path else "?"
        with urllib.request.urlopen(f"{self.url}{path}{sep}client={client}", timeout=10) as r:
            return r.read()

    def state(self, client="test"):
        return json.loads(self.get("/api/state", client))

    def post(self, what, client="test"):
        sep = "&" if "?" in what else "?"
        req = urllib.request.Request(f"{self.url}/api/{what}{sep}client={client}", data=b"", method="POST")
        with urllib.request.urlopen(req, timeout=10) as r:
            return r.read()

    def wait(self, timeout=120):
        out, err = self.proc.communicate(timeout=timeout)
        return self.proc.returncode, out, err

    def close(self):
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.communicate()


def until(condition, timeout=20, every=0.05):
    """Polls condition() until it is true; fails after timeout seconds."""
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        value = condition()
        if value:
            return value
        time.sleep(every)
    raise AssertionError(f"not within {timeout} s: {condition}")


def http_status(url):
    try:
        with urllib.request.urlopen(url, timeout=10) as r:
            return r.status
    except urllib.error.HTTPError as e:
        return e.code
