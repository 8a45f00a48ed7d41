"""Starting `neuroloop run --serve` and talking to its page's routes, for the live page's tests and bench."""
import json
import re
import subprocess
import time
import urllib.error
import urllib.request

from conftest import BINARY, REPO

ADDRESS = re.compile(r"serving \S+ live at (http://\S+)/\?token=([0-9a-f]+)")


class LiveRun:
    """A served run: its process, the page's base URL and its run directory."""

    def __init__(self, scene, out, *args, serve="127.0.0.1:0"):
        self.out = out
        cmd = [BINARY, "run", str(REPO / "scenes" / scene), "--out", str(out), "--overwrite", *args]
        if serve:
            cmd += ["--serve", serve]
        self.proc = subprocess.Popen(cmd, cwd=REPO, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        self.url = self.token = None
        if serve:
            line = self.proc.stdout.readline()
            m = ADDRESS.search(line)
            if not m:
                self.proc.kill()
                raise AssertionError(f"no address printed: {line!r} {self.proc.stderr.read()}")
            self.url, self.token = m.group(1), m.group(2)

    @property
    def page(self):
        """The address the run printed: the page, with its token."""
        return f"{self.url}/?token={self.token}"

    @property
    def port(self):
        return int(self.url.rsplit(":", 1)[1])

    def request(self, path, client="test", data=None, headers=None):
        sep = "&" if "?" in path else "?"
        h = {"X-NeuroLoop-Token": self.token, **(headers or {})}
        return urllib.request.Request(f"{self.url}{path}{sep}client={client}", data=data, headers=h, method="GET" if data is None else "POST")

    def get(self, path, client="test"):
        with urllib.request.urlopen(self.request(path, client), timeout=10) as r:
            return r.read()

    def state(self, client="test"):
        return json.loads(self.get("/api/state", client))

    def post(self, what, client="test", data=b"", headers=None):
        with urllib.request.urlopen(self.request(f"/api/{what}", client, data, headers), timeout=10) as r:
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


def http_status(url, token=None):
    """The status of a GET of url (a Request is sent as it is), with the token as a header if given."""
    req = url if isinstance(url, urllib.request.Request) else urllib.request.Request(url, headers={"X-NeuroLoop-Token": token} if token else {})
    try:
        with urllib.request.urlopen(req, timeout=10) as r:
            return r.status
    except urllib.error.HTTPError as e:
        return e.code
