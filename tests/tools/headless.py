"""Headless Chromium for the tests of the HTML pages: SwiftShader WebGL, every host name
unresolvable (no network), a profile in the work folder; exit 77 (skipped) without chromium."""
import os
import re
import shutil
import subprocess
import sys


class Browser:
    def __init__(self, work):
        self.chromium = shutil.which("chromium") or shutil.which("chromium-browser")
        if not self.chromium:
            print("no chromium: skipped")
            sys.exit(77)
        self.flags = ["--headless=new", "--disable-gpu", "--no-sandbox", "--enable-unsafe-swiftshader",
                      "--use-angle=swiftshader", "--host-resolver-rules=MAP * ~NOTFOUND", "--window-size=1000,700",
                      "--virtual-time-budget=5000", "--hide-scrollbars", "--no-first-run",
                      "--user-data-dir=" + os.path.join(work, "profile")]

    def run(self, *args):
        return subprocess.run([self.chromium, *self.flags, *args], capture_output=True, text=True, timeout=120)

    def load(self, checks, name, url):
        """The DOM after load (--dump-dom) and the body's attributes; checks that it loaded without an
        error (body data-status="ok", #errors empty)."""
        dom = self.run("--dump-dom", url).stdout
        body = re.search(r"<body([^>]*)>", dom)
        attrs = dict(re.findall(r'([\w-]+)="([^"]*)"', body.group(1))) if body else {}
        errors = re.search(r'<div id="errors">(.*?)</div>', dom, re.S)
        checks.that(attrs.get("data-status") == "ok" and errors is not None and not errors.group(1).strip(),
                    f"{name}: the page loads without an error", f"{attrs} {errors.group(1)[:300] if errors else dom[:300]}")
        return dom, attrs


def self_contained(checks, name, page):
    """Checks that the page names no address and no external script or style sheet."""
    external = re.findall(r'https?://|<script[^>]* src=|<link[^>]*>', page)
    checks.that(not external, f"{name}: self-contained (no address, no external script or style)", str(external[:3]))


def block(page, name):
    """The text of the page's data block <script ... id="meshbrep-NAME">."""
    return re.search(f'<script type="[^"]+" id="meshbrep-{name}">(.*?)</script>', page, re.S).group(1)
