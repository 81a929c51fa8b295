#!/usr/bin/env python3
"""A PNG of a viewer page (`regrasp view`, `regrasp plan --view`) in Debian's headless Chromium, e.g. for
the README's pictures:

    /usr/bin/python3 scripts/view-screenshot.py PAGE.html OUT.png [--time T] [--grasp K] [--layer NAME=on|off]...
                                              [--causes C,C] [--width 1220] [--height 1300] [--measure N]

--time T sets the timeline to plan time T (s; default: the start), --grasp K shows phi of grasp K, --layer
switches a layer (walls, movables, goal, areas, phi, grasps, path, labels, attempts), --causes filters the
attempts. --measure N loads the page N more times and prints its size and the median load time (navigation
start to the load event, and to the end of the viewer's script, in headless Chromium). Needs chromium, chromium-driver and python3-selenium (scripts/deps.sh)."""
import argparse
import os
import shutil
import sys
import tempfile
import time

from selenium import webdriver
from selenium.webdriver.chrome.service import Service


def load(driver, page):
    """Opens the page and waits (30 s at most) until the viewer has drawn it (it inflates its arrays first)."""
    driver.get("file://" + os.path.abspath(page))
    for _ in range(300):
        if driver.execute_script("return !!(window.regraspView && regraspView.ready) || !!window.regraspViewError"):
            break
        time.sleep(0.1)
    if not driver.execute_script("return !!(window.regraspView && regraspView.ready)"):
        sys.exit("%s: the viewer did not draw the page: %s" % (page, driver.execute_script("return window.regraspViewError")))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("page")
    p.add_argument("out")
    p.add_argument("--time", type=float)
    p.add_argument("--grasp", type=int)
    p.add_argument("--layer", action="append", default=[])
    p.add_argument("--causes")
    p.add_argument("--width", type=int, default=1220)
    p.add_argument("--height", type=int, default=1300)
    p.add_argument("--measure", type=int, default=0)
    a = p.parse_args()
    profile = tempfile.mkdtemp(prefix="regrasp-chromium-")
    options = webdriver.ChromeOptions()
    options.binary_location = shutil.which("chromium") or "/usr/bin/chromium"
    for flag in ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--disable-dev-shm-usage", "--hide-scrollbars", "--force-device-scale-factor=1",
                 "--user-data-dir=" + profile, "--window-size=%d,%d" % (a.width, a.height)):
        options.add_argument(flag)
    driver = webdriver.Chrome(service=Service(shutil.which("chromedriver") or "/usr/bin/chromedriver"), options=options)
    try:
        load(driver, a.page)
        for layer in a.layer:
            name, _, state = layer.partition("=")
            driver.execute_script("regraspView.setLayer(arguments[0], arguments[1])", name, state != "off")
        if a.grasp is not None:
            driver.execute_script("const s = document.getElementById('grasp-select'); s.value = String(arguments[0]);"
                                  "s.dispatchEvent(new Event('change'))", a.grasp)
        if a.causes:
            driver.execute_script("regraspView.setCauses(arguments[0])", a.causes.split(","))
        if a.time is not None:
            driver.execute_script("regraspView.setTime(arguments[0])", a.time)
        driver.save_screenshot(a.out)
        if a.measure:
            loads, readies = [], []
            for _ in range(a.measure):
                driver.get("about:blank")
                load(driver, a.page)
                t = driver.execute_script("const n = performance.getEntriesByType('navigation')[0];"
                                          "return [n.loadEventEnd, regraspView.readyMs]")
                loads.append(t[0])
                readies.append(t[1])
            loads.sort()
            readies.sort()
            print("%s: %d bytes; load event %.0f ms, viewer drawn %.0f ms (median of %d; min %.0f, max %.0f ms)"
                  % (a.page, os.path.getsize(a.page), loads[len(loads) // 2], readies[len(readies) // 2], a.measure,
                     loads[0], loads[-1]))
    finally:
        driver.quit()
        shutil.rmtree(profile, ignore_errors=True)
    print(a.out)


if __name__ == "__main__":
    main()
