#!/usr/bin/env python3
"""Browser tests of the viewer page (`regrasp view`, `regrasp plan --view`) in headless Chromium.

    view_browser.py --regrasp BIN --source SRC --pages DIR make|load|slider|layers|failures|bench|turning

`make` writes the pages into DIR (a CTest fixture); the others open them in Debian's chromium through
chromedriver (python3-selenium) and check what a user sees: the page's own state and the pixels of a
screenshot. Exit 77 (CTest SKIP_RETURN_CODE) with a message when chromium, chromedriver or selenium
is missing; never a silent pass.
"""
import argparse
import json
import math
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
AGENT_RGB = (0xF2, 0xC5, 0x00)  # view.js AGENT
WALL_RGB = (0x7A, 0x4A, 0x22)   # view.js WALL
TARGET_RGB = (0x2F, 0x6F, 0xD6)  # view.js TARGET
HELD_RGB = (0x2F, 0xA8, 0x4F)    # view.js HELD


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def check(condition, message):
    if not condition:
        fail(message)
    print("ok: " + message)


# ---- pages ----------------------------------------------------------------------------------------
def run(cmd, ok_codes=(0,)):
    print("$ " + " ".join(cmd), flush=True)
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    print(p.stdout[-3000:])
    if p.returncode not in ok_codes:
        fail("%s exited %d" % (cmd[1], p.returncode))


def make_pages(a):
    os.makedirs(a.pages, exist_ok=True)
    scenes = os.path.join(a.source, "scenes")
    # A multi-object plan: the block is carried out of the corridor, then the target through it.
    run([a.regrasp, "plan", os.path.join(scenes, "test", "blocked_corridor.yaml"), "--seed", "1", "--time-limit", "120",
         "-o", os.path.join(a.pages, "multi.json"), "--view", os.path.join(a.pages, "multi.html")])
    # A failed run: RND on Maze3 with a budget of 40 NLP solves (deterministic, no wall-time dependence):
    # a timeout after failures of three causes.
    run([a.regrasp, "plan", os.path.join(scenes, "maze3.yaml"), "--method", "rnd", "--seed", "1", "--max-nlp-solves", "40",
         "-o", os.path.join(a.pages, "failed.json"), "--view", os.path.join(a.pages, "failed.html")], ok_codes=(1,))
    run([a.regrasp, "view", os.path.join(a.pages, "multi.json"), "-o", os.path.join(a.pages, "multi_from_json.html")])
    # The same failed run from its PLAN.json alone (which keeps the attempts).
    run([a.regrasp, "view", os.path.join(a.pages, "failed.json"), "-o", os.path.join(a.pages, "failed_from_json.html")])
    run([a.regrasp, "view", os.path.join(scenes, "tunnel.yaml"), "-o", os.path.join(a.pages, "scene.html")])
    run([a.regrasp, "map", os.path.join(scenes, "maze1.yaml"), "--json", os.path.join(a.pages, "map.json")])
    run([a.regrasp, "view", os.path.join(a.pages, "map.json"), "-o", os.path.join(a.pages, "map.html")])
    # A yaw agent's plan that turns the bar round a corner (PLAN.json waypoints [t, x, y, yaw]).
    run([a.regrasp, "plan", os.path.join(scenes, "test", "bar_corner_side.yaml"), "--seed", "1", "--time-limit", "120",
         "-o", os.path.join(a.pages, "turning.json"), "--view", os.path.join(a.pages, "turning.html")])
    bench = os.path.join(a.source, "tests", "data", "bench")  # a slice of a paper-suite bench folder
    run([a.regrasp, "view", bench, "-o", os.path.join(a.pages, "bench.html")])


# ---- the browser ----------------------------------------------------------------------------------
def browser():
    chromium = shutil.which("chromium")
    driver_bin = shutil.which("chromedriver") or ("/usr/bin/chromedriver" if os.path.exists("/usr/bin/chromedriver") else None)
    try:
        from selenium import webdriver
    except ImportError:
        print("SKIP: python3-selenium is not installed (scripts/deps.sh installs chromium chromium-driver python3-selenium)")
        sys.exit(SKIP)
    if not chromium or not driver_bin:
        print("SKIP: %s not found (scripts/deps.sh installs chromium chromium-driver python3-selenium)"
              % ("chromium" if not chromium else "chromedriver"))
        sys.exit(SKIP)
    # Chromium and chromedriver are started here and reached on 127.0.0.1 only. Selenium's Service and
    # chromedriver's own launch of Chromium connect through the name "localhost", which does not
    # resolve on a bare Debian (a debootstrap chroot has no /etc/hosts).
    profile = tempfile.mkdtemp(prefix="regrasp-chromium-")
    logs = tempfile.mkdtemp(prefix="regrasp-browser-logs-")
    procs = []

    def give_up(message):
        for p in procs:
            p.kill()
        tails = "".join("\n--- %s:\n%s" % (f, open(os.path.join(logs, f), errors="replace").read()[-2000:])
                        for f in sorted(os.listdir(logs)))
        fail(message + tails)

    def start(name, cmd):
        procs.append(subprocess.Popen(cmd, stdout=open(os.path.join(logs, name), "wb"), stderr=subprocess.STDOUT))
        return procs[-1]

    chrome = start("chromium.log", [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                                    "--no-first-run", "--disable-background-networking", "--disable-component-update",
                                    "--disable-sync", "--disable-dev-shm-usage", "--user-data-dir=" + profile,
                                    "--window-size=1280,1400", "--force-device-scale-factor=1", "--hide-scrollbars",
                                    "--remote-debugging-address=127.0.0.1", "--remote-debugging-port=0",
                                    "about:blank"])
    active_port = os.path.join(profile, "DevToolsActivePort")
    for _ in range(600):  # Chromium writes the port it listens on into the profile
        if chrome.poll() is not None or (os.path.exists(active_port) and open(active_port).read().strip()):
            break
        time.sleep(0.1)
    if chrome.poll() is not None or not os.path.exists(active_port):
        give_up("chromium did not start its DevTools server (exit %s)" % chrome.poll())
    devtools_port = int(open(active_port).read().split()[0])

    port = free_port()
    server = start("chromedriver.log", [driver_bin, "--port=%d" % port])
    url = "http://127.0.0.1:%d" % port
    for _ in range(300):
        if server.poll() is not None or reachable(url + "/status"):
            break
        time.sleep(0.1)
    if server.poll() is not None or not reachable(url + "/status"):
        give_up("chromedriver did not answer on " + url)
    options = webdriver.ChromeOptions()
    options.debugger_address = "127.0.0.1:%d" % devtools_port
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    try:
        driver = webdriver.Remote(command_executor=url, options=options)
    except Exception as e:  # selenium's errors carry chromedriver's message
        give_up("chromedriver could not attach to chromium on 127.0.0.1:%d: %s" % (devtools_port, e))
    driver.set_page_load_timeout(60)
    driver.regrasp_profile, driver.regrasp_logs, driver.regrasp_procs = profile, logs, procs
    return driver


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def reachable(url):
    try:
        with urllib.request.build_opener(urllib.request.ProxyHandler({})).open(url, timeout=2) as r:
            return r.status == 200
    except (OSError, ValueError):
        return False


def close(driver):
    try:  # Chromium was started here, so chromedriver's quit leaves it running: close it over CDP
        driver.execute_cdp_cmd("Browser.close", {})
    except Exception:
        pass
    driver.quit()
    for p in reversed(driver.regrasp_procs):
        p.terminate()
        try:
            p.wait(timeout=10)
        except subprocess.TimeoutExpired:
            p.kill()
    shutil.rmtree(driver.regrasp_profile, ignore_errors=True)
    shutil.rmtree(driver.regrasp_logs, ignore_errors=True)


def open_page(driver, path):
    driver.get("file://" + os.path.abspath(path))
    ready = False
    for _ in range(300):  # the page inflates its packed arrays asynchronously
        ready = driver.execute_script("return !!(window.regraspView && window.regraspView.ready === true)")
        if ready or console_errors_peek(driver):
            break
        driver.execute_script("return new Promise(r => setTimeout(r, 100))")
    check(ready, os.path.basename(path) + ": the page's script ran to the end (regraspView.ready; console: %s)"
          % ("" if ready else console_errors(driver)))


def console_errors_peek(driver):
    """Whether the viewer's script has stopped on an error (view.js sets window.regraspViewError)."""
    return driver.execute_script("return !!window.regraspViewError")


def console_errors(driver):
    return [e for e in driver.get_log("browser") if e.get("level") == "SEVERE"]


def png_pixels(data, last_row=None):
    """Width, height and a pixel(x, y) -> (r, g, b) of an 8-bit RGB or RGBA PNG (as Chromium writes), rows
    decoded up to last_row (all by default)."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, width = 8, b"", 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and colour in (2, 6) and interlace == 0, "unsupported PNG"
            bpp = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw, stride = zlib.decompress(idat), width * bpp
    rows, prev, i = [], bytearray(stride), 0
    for _ in range(height if last_row is None else min(height, last_row + 1)):
        f, line = raw[i], bytearray(raw[i + 1:i + 1 + stride])
        i += 1 + stride
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b, c = prev[x], (prev[x - bpp] if x >= bpp else 0)
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return width, height, lambda x, y: tuple(rows[y][x * bpp:x * bpp + 3])


def pixel_at(driver, px):
    x, y = int(round(px[0])), int(round(px[1]))
    _, _, pixel = png_pixels(driver.get_screenshot_as_png(), y)
    return pixel(x, y)


def near(rgb, want, tol=40):
    return all(abs(int(p) - int(q)) <= tol for p, q in zip(rgb, want))


# ---- an independent reading of PLAN.json ------------------------------------------------------------
def planned_agent(plan, t):
    w = [p for ph in plan["phases"] for p in ph["path"]]
    if t <= w[0][0]:
        return w[0][1:3]
    for a, b in zip(w, w[1:]):
        if a[0] <= t <= b[0]:
            f = (t - a[0]) / (b[0] - a[0])
            return [a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2])]
    return w[-1][1:3]


# ---- the checks -----------------------------------------------------------------------------------
def check_load(a, driver):
    for name in ("multi.html", "failed.html", "multi_from_json.html", "failed_from_json.html", "scene.html", "map.html",
                 "bench.html"):
        path = os.path.join(a.pages, name)
        open_page(driver, path)
        errors = console_errors(driver)
        check(not errors, name + ": no console error (%s)" % errors)
        loads = driver.execute_script("return performance.getEntriesByType('resource').map(e => e.name)")
        check(loads == [], name + ": loads nothing from anywhere (%s)" % loads)
        print("   %s: %d bytes" % (name, os.path.getsize(path)))
    # The page of MAP.json rebuilt the map the file describes.
    m = json.load(open(os.path.join(a.pages, "map.json")))
    open_page(driver, os.path.join(a.pages, "map.html"))
    page = driver.execute_script("const m = regraspView.data.map; return [m.areas, m.voxel, m.min_regrasps, m.grasps]")
    check(page == [m["areas"], m["voxel"], m["min_regrasps"], m["grasps"]],
          "map.html: areas, voxel, min_regrasps, grasps %s as MAP.json says" % page)


def check_slider(a, driver):
    plan = json.load(open(os.path.join(a.pages, "multi.json")))
    open_page(driver, os.path.join(a.pages, "multi.html"))
    st0 = driver.execute_script("return regraspView.state()")
    t0, t1 = driver.execute_script("return [regraspView.t0, regraspView.t1]")
    # A time in the first transfer phase (the block carried): the held object and the grasp show.
    transfer = next(ph for ph in plan["phases"] if ph["kind"] == "transfer")
    t = 0.5 * (transfer["path"][0][0] + transfer["path"][-1][0])
    slider = driver.find_element("id", "slider")
    value = round(1000 * (t - t0) / (t1 - t0))
    t = t0 + (t1 - t0) * value / 1000  # the slider's own step
    # Move the slider as a user does: focus it, then the keyboard (Home, then Right value times).
    from selenium.webdriver.common.keys import Keys
    slider.click()
    slider.send_keys(Keys.HOME)
    driver.execute_script("arguments[0].value = arguments[1]; arguments[0].dispatchEvent(new Event('input'))",
                          slider, value - 1)
    slider.send_keys(Keys.ARROW_RIGHT)
    st = driver.execute_script("return regraspView.state()")
    check(abs(st["t"] - t) < 1e-9, "slider at %d/1000 sets t = %.4f s (page %.4f)" % (value, t, st["t"]))
    want = planned_agent(plan, t)
    got = st["plan"]["agent"]
    check(max(abs(got[0] - want[0]), abs(got[1] - want[1])) < 1e-9,
          "page's agent %s is the planned position %s at t" % (got, want))
    check(st["plan"]["held"] == transfer["object"], "the object carried then is %s" % transfer["object"])
    check(st["replay"] is not None and abs(st["replay"]["plan_t"] - t) < 0.2,
          "the replay beside it is at plan time %.3f" % (st["replay"] or {}).get("plan_t", -1))
    px = driver.execute_script("return regraspView.toPixel(arguments[0], arguments[1])", *want)
    check(near(pixel_at(driver, px), AGENT_RGB), "screenshot: the agent's colour at its planned position %s" % px)
    start = st0["plan"]["agent"]
    if (start[0] - want[0]) ** 2 + (start[1] - want[1]) ** 2 > (2.2 * 0.15) ** 2:
        px0 = driver.execute_script("return regraspView.toPixel(arguments[0], arguments[1])", *start)
        check(not near(pixel_at(driver, px0), AGENT_RGB), "screenshot: no agent left at the start %s" % px0)
    # Play and pause: time advances, then stays.
    driver.find_element("id", "play").click()
    for _ in range(100):  # animation frames come later on a loaded machine: wait up to 10 s
        driver.execute_script("return new Promise(r => setTimeout(r, 100))")
        if driver.execute_script("return regraspView.time") > t + 0.05:
            break
    driver.find_element("id", "play").click()
    check(driver.execute_script("return regraspView.playing") is False, "the play button pauses again")
    tp = driver.execute_script("return regraspView.time")
    check(tp > t, "play advances the time (%.3f -> %.3f s)" % (t, tp))
    driver.execute_script("return new Promise(r => setTimeout(r, 300))")
    check(driver.execute_script("return regraspView.time") == tp, "pause stops it")
    driver.find_element("id", "step-forward").click()
    check(driver.execute_script("return regraspView.time") > tp, "step forward")


def check_layers(a, driver):
    open_page(driver, os.path.join(a.pages, "multi.html"))
    scene = driver.execute_script("return regraspView.data.scene")
    wall = scene["obstacles"][0]["shape"]["polygons"][0]
    cx = sum(p[0] for p in wall) / len(wall)
    cy = sum(p[1] for p in wall) / len(wall)
    px = driver.execute_script("return regraspView.toPixel(arguments[0], arguments[1])", cx, cy)
    check(near(pixel_at(driver, px), WALL_RGB), "screenshot: a wall at %s" % px)
    driver.find_element("id", "layer-walls").click()
    check(driver.execute_script("return regraspView.layers.walls") is False, "the walls layer is off")
    check(not near(pixel_at(driver, px), WALL_RGB), "screenshot: no wall there with the layer off")
    driver.find_element("id", "layer-walls").click()
    check(near(pixel_at(driver, px), WALL_RGB), "screenshot: the wall is back")
    # The map's areas: a free cell of an area is coloured with the layer on, white without.
    m = driver.execute_script("const m = regraspView.data.map; return {nx: m.nx, ny: m.ny, origin: m.origin, "
                              "voxel: m.voxel, grasps: m.grasps, cell_area: Array.from(m.cell_area)}")
    check(len(m["cell_area"]) == m["nx"] * m["ny"], "the page inflated the map's %d cells" % (m["nx"] * m["ny"]))
    cell = next(i for i, v in enumerate(m["cell_area"]) if v >= 0 and i % m["nx"] > 2)
    x = m["origin"][0] + m["voxel"] * (cell % m["nx"] + 0.5)
    y = m["origin"][1] + m["voxel"] * (cell // m["nx"] + 0.5)
    driver.execute_script("regraspView.setLayer('path', false); regraspView.setLayer('movables', false);"
                          "regraspView.setTime(regraspView.t1)")
    pxa = driver.execute_script("return regraspView.toPixel(arguments[0], arguments[1])", x, y)
    on = pixel_at(driver, pxa)
    driver.find_element("id", "layer-areas").click()
    off = pixel_at(driver, pxa)
    check(on != (255, 255, 255) and near(off, (255, 255, 255), 3),
          "screenshot: map area colour %s with the layer on, white %s with it off" % (on, off))
    # phi of one grasp: choosing grasp k (the one of highest phi in that cell) colours the cell by phi,
    # a saturated colour of the heat scale (phi = 0 would be grey).
    phi = driver.execute_script("const m = regraspView.data.map;"
                                "return Array.from(m.phi.subarray(arguments[0] * m.grasps, (arguments[0] + 1) * m.grasps))",
                                cell)
    phi = [0] * (cell * m["grasps"]) + phi
    k = max(range(m["grasps"]), key=lambda g: phi[cell * m["grasps"] + g])
    check(phi[cell * m["grasps"] + k] > 128, "grasp %d has phi %.2f in that cell" % (k, phi[cell * m["grasps"] + k] / 255))
    driver.find_element("id", "layer-phi").click()
    from selenium.webdriver.support.ui import Select
    Select(driver.find_element("id", "grasp-select")).select_by_value(str(k))
    check(driver.execute_script("return regraspView.grasp") == k, "grasp %d chosen for phi" % k)
    rgb = pixel_at(driver, pxa)
    check(max(rgb) - min(rgb) > 60, "screenshot: phi of grasp %d drawn in the heat colours (%s)" % (k, rgb))
    driver.find_element("id", "layer-phi").click()
    check(near(pixel_at(driver, pxa), (255, 255, 255), 3), "screenshot: white again with the phi layer off")
    # Zoom: the wheel over a wall corner magnifies about the pointer (the point under it stays), a double
    # click shows the whole scene again.
    corner = wall[0]
    at = driver.execute_script("return regraspView.toPixel(arguments[0], arguments[1])", *corner)
    far = driver.execute_script("return regraspView.toPixel(arguments[0], arguments[1])", cx, cy)
    driver.execute_script("document.getElementById('plan-canvas').dispatchEvent(new WheelEvent('wheel', "
                          "{clientX: arguments[0], clientY: arguments[1], deltaY: -500, bubbles: true, cancelable: true}))",
                          *at)
    z = driver.execute_script("return regraspView.zoom.z")
    after = driver.execute_script("return regraspView.toPixel(arguments[0], arguments[1])", *corner)
    far2 = driver.execute_script("return regraspView.toPixel(arguments[0], arguments[1])", cx, cy)
    # (a MouseEvent's clientX, clientY are whole pixels: the point under the pointer is within half a pixel)
    check(abs(z - 2.718) < 0.01 and abs(after[0] - at[0]) <= 0.5 * z and abs(after[1] - at[1]) <= 0.5 * z,
          "the wheel zooms x%.2f about the pointer (corner at %s, then %s)" % (z, at, after))
    d0, d1 = (far[0] - at[0], far[1] - at[1]), (far2[0] - at[0], far2[1] - at[1])
    check(abs(d1[0] - z * d0[0]) <= 0.5 * z and abs(d1[1] - z * d0[1]) <= 0.5 * z and abs(d0[0]) + abs(d0[1]) > 20,
          "distances from it grow x%.2f" % z)
    px2 = driver.execute_script("return regraspView.toPixel(arguments[0], arguments[1])", cx, cy)
    r = driver.execute_script("const r = document.getElementById('plan-canvas').getBoundingClientRect();"
                              "return [r.left, r.top, r.right, r.bottom]")
    if r[0] + 2 < px2[0] < r[2] - 2 and r[1] + 2 < px2[1] < r[3] - 2:
        check(near(pixel_at(driver, px2), WALL_RGB), "screenshot: the wall's centre drawn where it is now %s" % px2)
    driver.execute_script("document.getElementById('plan-canvas').dispatchEvent(new MouseEvent('dblclick', {bubbles: true}))")
    check(driver.execute_script("return regraspView.zoom") == {"z": 1, "x": 0, "y": 0}, "a double click resets the zoom")


def check_failures(a, driver):
    plan = json.load(open(os.path.join(a.pages, "failed.json")))
    check(not plan["solved"] and plan.get("failures"), "the run failed (%s) with failures %s"
          % (plan["status"], plan.get("failures")))
    check(len(plan.get("attempts", [])) >= sum(plan["failures"].values()),
          "PLAN.json keeps the search's %d attempts" % len(plan.get("attempts", [])))
    # The page `plan --view` wrote and the one `regrasp view PLAN.json` wrote list the same attempts.
    for page in ("failed.html", "failed_from_json.html"):
        check_failure_page(driver, os.path.join(a.pages, page), plan)


def check_failure_page(driver, path, plan):
    name = os.path.basename(path)
    open_page(driver, path)
    labels = driver.execute_script(
        "return Array.from(document.querySelectorAll('#cause-filter label.cause'))"
        ".map(l => [l.dataset.cause, Number(l.dataset.count), l.offsetParent !== null])")
    shown = {c: n for c, n, visible in labels if visible}
    want = {c: n for c, n in plan["failures"].items()}
    check(all(shown.get(c) == n for c, n in want.items()),
          "%s lists every cause of PLAN.json with its count: page %s, PLAN.json %s" % (name, shown, want))
    text = driver.find_element("id", "failure-counts").text
    check(all(c in text for c in want), name + ": the failure counts are printed: " + text)
    rows = driver.execute_script("return regraspView.visibleAttempts().length")
    total = driver.execute_script("return regraspView.data.attempts.length")
    check(rows == total == len(plan["attempts"]), "%s: the table lists all %d attempts" % (name, total))
    cause = max(want, key=want.get)
    for c, _, _ in labels:  # filter: only `cause`, by clicking the other boxes off
        if c != cause:
            driver.find_element("id", "cause-" + c).click()
    visible = driver.execute_script(
        "return Array.from(document.querySelectorAll('#attempts-table tbody tr')).map(r => r.dataset.cause)")
    check(visible and set(visible) == {cause} and len(visible) == shown[cause],
          "%s filtered by %s: %d rows, all of that cause" % (name, cause, len(visible)))


def check_bench(a, driver):
    open_page(driver, os.path.join(a.pages, "bench.html"))
    column = lambda: driver.execute_script(
        "const i = Array.from(document.querySelectorAll('#bench-table thead th')).findIndex(t => t.dataset.column === 'time_s');"
        "return Array.from(document.querySelectorAll('#bench-table tbody tr')).map(r => Number(r.children[i].textContent))")
    header = driver.find_element("css selector", "#bench-table th[data-column='time_s']")
    header.click()
    up = column()
    check(len(up) > 10 and up == sorted(up), "sorted by time_s ascending (%d rows)" % len(up))
    header.click()
    down = column()
    check(down == sorted(up, reverse=True), "a second click sorts descending")
    dots = driver.execute_script("return document.querySelectorAll('#bench-plot circle').length")
    check(dots > 10, "the time-vs-regrasps plot has %d points" % dots)


def check_turning(a, driver):
    plan = json.load(open(os.path.join(a.pages, "turning.json")))
    open_page(driver, os.path.join(a.pages, "turning.html"))
    # An independent reading of PLAN.json: the last transfer's place, the object turned by the agent's
    # turn since the pick (the target starts at yaw 0 relative to its shape: one turning transfer).
    transfer = [ph for ph in plan["phases"] if ph["kind"] == "transfer"][-1]
    first, last = transfer["path"][0], transfer["path"][-1]
    turn = last[3] - first[3]
    check(abs(turn) > 0.5, "the plan turns the bar (%.3f rad)" % turn)
    c, s = math.cos(turn), math.sin(turn)
    g = transfer["grasp"]
    want = [last[1] - (c * g[0] - s * g[1]), last[2] - (s * g[0] + c * g[1]), turn]
    driver.execute_script("regraspView.setLayer('path', false); regraspView.setTime(regraspView.t1)")
    st = driver.execute_script("return regraspView.state()")
    got = st["plan"]["objects"][transfer["object"]]
    check(max(abs(p - q) for p, q in zip(got, want)) < 1e-9, "the page's bar %s is at the planned pose %s" % (got, want))
    rs = st["replay"]["objects"][transfer["object"]]
    check(abs(rs[2] - turn) < 0.05, "the replayed bar's yaw %.4f is the planned turn %.4f" % (rs[2], turn))
    # The bar's far end (0.45 m along its length from the centre, turned) is drawn in the target's
    # colour (the held one's while the transfer ends the plan).
    end = [want[0] + 0.45 * c, want[1] + 0.45 * s]
    px = driver.execute_script("return regraspView.toPixel(arguments[0], arguments[1])", *end)
    colour = TARGET_RGB if st["plan"]["held"] is None else HELD_RGB
    check(near(pixel_at(driver, px), colour), "screenshot: the turned bar's end %s in the bar's colour" % px)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--regrasp", required=True)
    p.add_argument("--source", required=True)
    p.add_argument("--pages", required=True)
    p.add_argument("what", choices=["make", "load", "slider", "layers", "failures", "bench", "turning"])
    a = p.parse_args()
    if a.what == "make":
        make_pages(a)
        return
    driver = browser()
    try:
        globals()["check_" + a.what](a, driver)
    finally:
        close(driver)


if __name__ == "__main__":
    main()
