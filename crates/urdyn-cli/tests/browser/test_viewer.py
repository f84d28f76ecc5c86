#!/usr/bin/env python3
"""`urdyn view` in a real browser (headless Chromium driven by Playwright), as `.ci/run` runs it.

For panda and solo12 (example-robot-data) and the shipped robots/planar_2r.urdf: starts
`urdyn view --no-open`, reads the URL from its first line, loads the page, waits until every
mesh has been tried, checks that no warning is shown, moves a joint slider, reads the
displayed τ_g and compares it with `urdyn dynamics --format json` at the state the page
reports (1e-9), and takes a screenshot of the 3-D view that must show the robot (enough
pixels change when the visual shapes are hidden). A robot whose mesh cannot be found must
list it under warnings and draw its collision box instead. Screenshots go to target/viewer/; with --update-docs the
panda one is also written to docs/viewer_panda.png (the README's picture).

    python crates/urdyn-cli/tests/browser/test_viewer.py --urdyn target/debug/urdyn \
        --robots DIR_OF_EXAMPLE_ROBOT_DATA_ROBOTS [--chromium /usr/bin/chromium] [--update-docs]

Needs `playwright` and `pillow` (pinned in .ci/run) and Debian's chromium.
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import time

from PIL import Image, ImageChops
from playwright.sync_api import sync_playwright

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", "..", ".."))

ROBOTS = {
    "panda": ("panda_description/urdf/panda.urdf", [], "panda_joint4", -1.2),
    "solo12": ("solo_description/robots/solo12.urdf", ["--floating-base"], "FL_KFE", -1.0),
    "planar_2r": (None, [], "joint2", 0.7),
}


def start(urdyn, urdf, flags):
    p = subprocess.Popen([urdyn, "view", urdf, "--no-open", *flags], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    url = p.stdout.readline().strip()
    assert url.startswith("http://127.0.0.1:") and "/?token=" in url, f"first line of stdout: {url!r}"
    return p, url


def wait(page, predicate, timeout):
    """Polls `predicate` (a JS expression) until true: Playwright's wait_for_function would
    evaluate a string, which the page's Content-Security-Policy (no 'unsafe-eval') forbids."""
    end = time.time() + timeout
    while not page.evaluate(f"() => Boolean({predicate})"):
        if time.time() > end:
            status = page.evaluate("() => document.getElementById('status').textContent")
            raise TimeoutError(f"waited {timeout} s for {predicate}; the page's status line: {status}")
        time.sleep(0.1)


def robot_pixels(page, png, toggle="#show-visual"):
    """Screenshots the 3-D view into `png`, then again with the page's `toggle` box unticked
    (the visual shapes; the skeleton of a robot without any): the fraction of pixels that
    differ is what the robot covers (0 for a blank canvas, and for meshes that did not draw).
    The two renders differ in nothing else, so any difference counts."""
    view = page.locator("#viewport")
    view.screenshot(path=png)
    page.click(toggle)
    page.wait_for_timeout(200)
    hidden = png.replace(".png", "-hidden.png")
    view.screenshot(path=hidden)
    page.click(toggle)
    a, b = Image.open(png).convert("RGB"), Image.open(hidden).convert("RGB")
    hist = ImageChops.difference(a, b).convert("L").histogram()
    os.remove(hidden)
    return sum(hist[3:]) / (a.size[0] * a.size[1])


def check_robot(browser, args, name):
    rel, flags, joint, value = ROBOTS[name]
    urdf = os.path.join(args.robots, rel) if rel else os.path.join(ROOT, "robots", f"{name}.urdf")
    server, url = start(args.urdyn, urdf, flags)
    try:
        page = browser.new_page(viewport={"width": 1400, "height": 900})
        errors = []
        page.on("pageerror", lambda e: errors.append(str(e)))
        page.goto(url)
        wait(page, "document.body.dataset.ready === '1'", 120)
        warnings = page.evaluate("window.urdyn.warnings")
        assert warnings == [], f"{name}: warnings shown: {warnings}"
        assert page.evaluate("window.urdyn.meshesPending") == 0
        assert not errors, f"{name}: page errors: {errors}"
        # Move one joint's slider (as a drag does: set the value, fire 'input').
        labels = page.evaluate("[...document.querySelectorAll('#sliders .slider span:first-child')].map(e => e.textContent)")
        index = next(i for i, text in enumerate(labels) if text.startswith(joint + " "))
        seq = int(page.evaluate("document.body.dataset.seq"))
        page.evaluate(
            """([i, x]) => { const s = document.querySelectorAll('#sliders input[type=range]')[i];
                 s.value = x; s.dispatchEvent(new Event('input', {bubbles: true})); }""", [index, value])
        wait(page, f"Number(document.body.dataset.seq) > {seq} && !document.body.dataset.busy", 30)
        q = page.evaluate("window.urdyn.state().q")
        shown = [float(t) for t in page.evaluate("[...document.querySelectorAll('#tau-g td.value')].map(e => e.textContent)")]
        ref = subprocess.run([args.urdyn, "dynamics", urdf, *flags, "--q", ",".join(repr(x) for x in q), "--format", "json"],
                             capture_output=True, text=True, check=True)
        g = json.loads(ref.stdout)["g"]
        assert len(shown) == len(g), (shown, g)
        err = max(abs(a - b) / max(1.0, abs(b)) for a, b in zip(shown, g))
        assert err < 1e-9, f"{name}: displayed τ_g differs from `urdyn dynamics` by {err:e}: {shown} vs {g}"
        moved = [k for k, (a, b) in enumerate(zip(q, json.loads(ref.stdout)["q"])) if a != b]
        assert not moved, moved
        page.wait_for_timeout(300)
        os.makedirs(args.out, exist_ok=True)
        png = os.path.join(args.out, f"{name}.png")
        toggle = "#show-visual" if rel else "#show-skeleton"  # the shipped robots have no meshes
        fraction = robot_pixels(page, png, toggle)
        assert fraction > (0.01 if rel else 0.0005), f"{name}: the robot is not drawn ({fraction:.2%} of the pixels change with {toggle})"
        page.screenshot(path=os.path.join(args.out, f"{name}-page.png"))
        print(f"{name}: {len(q)} coordinates, τ_g as shown within {err:.1e} of `urdyn dynamics`, "
              f"no warnings, the robot covers {fraction:.1%} of the view -> {png}")
        if name == "planar_2r":
            # The plane and the closed form (KaTeX), and a passive simulation played back.
            assert page.evaluate("document.getElementById('equations').dataset.rendered") == "1", "KaTeX did not render"
            assert "M_{11}" in page.evaluate("document.querySelector('#equations annotation').textContent")
            page.click("#sim-run")
            wait(page, "Number(document.getElementById('sim-time').max) > 0", 30)
            assert page.evaluate("document.getElementById('sim-status').textContent").startswith("passive RK4")
            # A trajectory written by `urdyn simulate`, loaded through the file picker.
            csv = os.path.join(args.out, "planar_2r_swing.csv")
            subprocess.run([args.urdyn, "simulate", urdf, "--q0", "1,0", "--duration", "1", "--dt", "0.001",
                            "--output", csv], check=True, capture_output=True)
            page.set_input_files("#sim-csv", csv)
            wait(page, "document.getElementById('sim-status').textContent.startsWith('planar_2r_swing.csv')", 30)
            assert page.evaluate("document.getElementById('sim-time').max") == "1000"
            print("planar_2r: closed form rendered by KaTeX, a passive run and an `urdyn simulate` CSV loaded")
        if args.update_docs and name == "panda":
            shutil.copy(os.path.join(args.out, f"{name}-page.png"), os.path.join(ROOT, "docs", "viewer_panda.png"))
        page.close()
    finally:
        server.terminate()
        server.wait(timeout=10)


def check_missing_mesh(browser, args):
    """A visual mesh that cannot be found: listed under warnings, its collision box drawn."""
    import tempfile

    with tempfile.TemporaryDirectory() as d:
        urdf = os.path.join(d, "r.urdf")
        with open(urdf, "w") as f:
            f.write("""<robot name="r"><link name="base"/>
              <link name="arm"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
                <visual><geometry><mesh filename="package://nowhere/arm.stl"/></geometry></visual>
                <collision><origin xyz="0 0 0.25"/><geometry><box size="0.1 0.1 0.5"/></geometry></collision></link>
              <joint name="j" type="continuous"><parent link="base"/><child link="arm"/><axis xyz="0 1 0"/></joint></robot>""")
        server, url = start(args.urdyn, urdf, [])
        try:
            page = browser.new_page(viewport={"width": 1000, "height": 700})
            page.goto(url)
            wait(page, "document.body.dataset.ready === '1'", 60)
            warnings = page.evaluate("window.urdyn.warnings")
            assert len(warnings) == 1 and "package 'nowhere'" in warnings[0] and "link 'arm'" in warnings[0], warnings
            assert page.is_visible("#warnings-box") and "package 'nowhere'" in page.inner_text("#warnings")
            png = os.path.join(args.out, "missing_mesh.png")
            fraction = robot_pixels(page, png)
            assert fraction > 0.005, f"the collision box of the missing mesh is not drawn ({fraction:.2%})"
            print(f"missing mesh: warned ({warnings[0]}), its collision box drawn ({fraction:.1%} pixels)")
            page.close()
        finally:
            server.terminate()
            server.wait(timeout=10)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--urdyn", default=os.path.join(ROOT, "target", "debug", "urdyn"))
    ap.add_argument("--robots", required=True, help="example-robot-data's robots/ folder")
    ap.add_argument("--chromium", default=shutil.which("chromium") or "/usr/bin/chromium")
    ap.add_argument("--out", default=os.path.join(ROOT, "target", "viewer"))
    ap.add_argument("--update-docs", action="store_true")
    args = ap.parse_args()
    start_time = time.time()
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=args.chromium, headless=True,
                                     args=["--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist"])
        os.makedirs(args.out, exist_ok=True)
        for name in ROBOTS:
            check_robot(browser, args, name)
        check_missing_mesh(browser, args)
        browser.close()
    print(f"viewer browser tests passed in {time.time() - start_time:.0f} s")


if __name__ == "__main__":
    sys.exit(main())
