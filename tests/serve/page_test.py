"""The operator's page of `stp serve` in headless Chromium: loads the page on a DEM, clicks a start
and a goal on the map, plans, waits for the path, and checks that the path, the altitude profile
and the download links appear; saves a screenshot.

    python3 page_test.py STP DEM SCREENSHOT.png [START_X,START_Y GOAL_X,GOAL_Y [BUDGET [INVALID_X,INVALID_Y]]]

Without a start and a goal it clicks at 30 % and 70 % of the map's width and height (the page
snaps a click to the nearest valid loiter centre). With INVALID, it first clicks there for the goal
and checks that the page snaps it with a note (not an error).

Exits 77 (skipped, with the reason) only when Selenium, Chromium or its driver is missing or
Chromium cannot start.
"""

import json
import os
import subprocess
import sys
import tempfile
import time
import urllib.request

SKIP = 77


def skip(reason):
    print("SKIPPED: " + reason)
    sys.exit(SKIP)


def fail(message):
    print("FAILED: " + message)
    sys.exit(1)


def chromium_says(flags):
    """What Chromium prints when it is started alone with `flags`: the reason for a start the driver
    reports only as a crash (a missing library, /dev/shm, a sandbox)."""
    try:
        run = subprocess.run(["/usr/bin/chromium", *flags, "--dump-dom", "about:blank"], capture_output=True,
                             text=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired) as e:
        return str(e)
    # Without a session bus Chromium logs D-Bus errors that say nothing about the failure.
    lines = [line for line in (run.stderr + run.stdout).splitlines() if line.strip() and "dbus/" not in line]
    return "exit %d: %s" % (run.returncode, " | ".join(lines[-6:]) or "no output")


def start_server(stp, dem, budget):
    server = subprocess.Popen([stp, "serve", dem, "--port", "0", "--budget", budget], stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True)
    line = server.stdout.readline()  # "stp serve: open http://127.0.0.1:PORT/ in a browser ..."
    if "http://" not in line:
        server.kill()
        fail("stp serve did not print its address: " + line + server.stderr.read())
    return server, line.split("open ")[1].split(" ")[0]


def main():
    stp, dem, screenshot = sys.argv[1:4]
    picks = [tuple(float(v) for v in a.split(",")) for a in sys.argv[4:6] if a]
    budget = sys.argv[6] if len(sys.argv) > 6 else "1"
    invalid = tuple(float(v) for v in sys.argv[7].split(",")) if len(sys.argv) > 7 else None
    try:
        from selenium import webdriver
        from selenium.common.exceptions import WebDriverException
        from selenium.webdriver.common.action_chains import ActionChains
        from selenium.webdriver.common.by import By
        from selenium.webdriver.support.ui import WebDriverWait
    except ImportError:
        skip("python3-selenium is not installed")
    for program in ("/usr/bin/chromium", "/usr/bin/chromedriver"):
        if not os.path.exists(program):
            skip(program + " is not installed (Debian's chromium and chromium-driver)")

    server, url = start_server(stp, dem, budget)
    profile = tempfile.TemporaryDirectory()
    driver = None
    try:
        options = webdriver.ChromeOptions()
        options.binary_location = "/usr/bin/chromium"
        # As root, on a machine whose network is closed: no sandbox, no background connections.
        flags = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--disable-dev-shm-usage", "--window-size=1500,1000", "--user-data-dir=" + profile.name)
        for flag in flags:
            options.add_argument(flag)
        try:
            driver = webdriver.Chrome(service=webdriver.ChromeService("/usr/bin/chromedriver"), options=options)
        except (WebDriverException, AttributeError) as e:
            try:  # Selenium 4.0-4.5 (Debian 12) has no ChromeService export
                from selenium.webdriver.chrome.service import Service
                driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
            except WebDriverException as e2:
                skip("Chromium cannot start here: " + str(e2).splitlines()[0] + " / " + str(e).splitlines()[0] +
                     "; chromium alone says: " + chromium_says(flags))
        driver.set_page_load_timeout(20)
        driver.get(url)
        wait = WebDriverWait(driver, 20)
        wait.until(lambda d: d.execute_script("return document.body.dataset.ready === '1'"))
        # Start and goal: valid loiter centres of the demo terrain, clicked where the map shows them.
        info = json.load(urllib.request.urlopen(url + "api/map"))
        x0, y0 = info["bounds"]["min_x"], info["bounds"]["min_y"]
        map_element = driver.find_element(By.ID, "map")
        size = map_element.size
        shown = {}
        b = info["bounds"]
        if not picks:
            picks = [(b["min_x"] + f * (b["max_x"] - b["min_x"]), b["min_y"] + f * (b["max_y"] - b["min_y"]))
                     for f in (0.3, 0.7)]

        def click(centre):
            point = driver.execute_script(
                "const p = window.stpMap.latLngToContainerPoint(L.latLng(arguments[1], arguments[0]));"
                "return [p.x, p.y];", centre[0] - x0, centre[1] - y0)
            # Selenium 4 offsets are from the element's centre.
            ActionChains(driver).move_to_element_with_offset(
                map_element, int(point[0] - size["width"] / 2), int(point[1] - size["height"] / 2)).click().perform()

        for kind, centre in zip(("start", "goal"), picks):
            if kind == "goal" and invalid:
                # A click on an invalid centre is snapped, with a neutral note that says how far and why.
                click(invalid)
                wait.until(lambda d: d.find_element(By.ID, "goalInfo").text != "not set")
                note = driver.find_element(By.ID, "pickMessage")
                if note.get_attribute("class") != "note" or " m to the nearest valid centre" not in note.text \
                        or "not valid: " not in note.text:
                    fail("the snapped goal is not shown as a note of how far and why: %r (class %r)"
                         % (note.text, note.get_attribute("class")))
                print("snap note: " + note.text)
            before = driver.find_element(By.ID, kind + "Info").text
            click(centre)
            wait.until(lambda d, k=kind, b=before: d.find_element(By.ID, k + "Info").text != b)
            shown[kind] = driver.find_element(By.ID, kind + "Info").text
            print(kind + ": " + shown[kind])
        plan = driver.find_element(By.ID, "plan")
        wait.until(lambda d: plan.is_enabled())
        plan.click()
        WebDriverWait(driver, 30 + float(budget)).until(lambda d: d.execute_script("return document.body.dataset.planned === '1'"))
        if driver.execute_script("return document.body.dataset.streamed") != "1":
            fail("the page did not follow its plan on the event stream")
        status = driver.find_element(By.ID, "status").text
        if not status.startswith("solved"):
            fail("the plan did not solve: " + status)
        segments = driver.execute_script(
            "let n = 0; window.stpMap.eachLayer((l) => { if (l instanceof L.Polyline && !(l instanceof L.Polygon)"
            " && l.getLatLngs().length === 2) n++; }); return n;")
        if segments < 10:
            fail("the path is drawn with %d segments" % segments)
        drawn = driver.find_element(By.ID, "profile").get_attribute("data-drawn")
        if not drawn or int(drawn) < 10:
            fail("the altitude profile is not drawn: %r" % drawn)
        # The profile and its legend are in view without scrolling (the window is 1500 x 1000).
        bottom, height = driver.execute_script(
            "return [document.getElementById('profile').getBoundingClientRect().bottom, window.innerHeight];")
        if bottom > height:
            fail("the altitude profile ends at %d px, below the window's %d px" % (bottom, height))
        legend = driver.find_element(By.ID, "profileLegend").text
        if not all(word in legend for word in ("path", "D-", "D+", "terrain")):
            fail("the profile's legend does not name the path, D-, D+ and the terrain: %r" % legend)
        links = [a.text for a in driver.find_elements(By.CSS_SELECTOR, "#downloads a")]
        expected = set(info["files"])
        if set(links) != expected:
            fail("download links %s, expected %s" % (links, sorted(expected)))
        for a in driver.find_elements(By.CSS_SELECTOR, "#downloads a"):
            with urllib.request.urlopen(a.get_attribute("href")) as response:
                if response.status != 200 or not response.read():
                    fail("download " + a.text + " is empty")
        summary = driver.find_element(By.ID, "summary").text
        if "length" not in summary or "margins" not in summary:
            fail("the summary lacks the length or the margins: " + summary)
        continue_button = driver.find_element(By.ID, "continue")
        if not continue_button.is_enabled():
            fail("Continue from the goal is not offered")
        continue_button.click()
        start_now = driver.find_element(By.ID, "startInfo").text
        if start_now != shown["goal"]:
            fail("Continue from the goal did not make the goal the start: " + start_now)
        # The second leg, back to the first start: two legs, and one mission of both.
        click(picks[0])
        wait.until(lambda d: d.find_element(By.ID, "goalInfo").text == shown["start"])
        plan.click()
        WebDriverWait(driver, 30 + float(budget)).until(
            lambda d: d.execute_script("return document.body.dataset.planned === '2'"))
        legs = driver.find_elements(By.CSS_SELECTOR, "#legs li")
        if len(legs) != 2:
            fail("%d legs listed after two joined plans" % len(legs))
        leg_links = driver.find_elements(By.CSS_SELECTOR, "#legDownloads a")
        if sorted(a.text for a in leg_links) != ["mission.plan", "mission.waypoints"]:
            fail("the two legs' mission is not offered: %s" % [a.text for a in leg_links])
        for a in leg_links:
            with urllib.request.urlopen(a.get_attribute("href")) as response:
                if response.status != 200 or not response.read():
                    fail("the legs' " + a.text + " is empty")
        # A third plan with a long budget, cancelled from the page.
        driver.find_element(By.ID, "continue").click()
        click(picks[1])
        wait.until(lambda d: d.find_element(By.ID, "goalInfo").text == shown["goal"])
        budget_input = driver.find_element(By.ID, "budget")
        budget_input.clear()
        budget_input.send_keys("20")
        plan.click()
        wait.until(lambda d: d.find_element(By.ID, "cancel").is_enabled())
        time.sleep(0.5)
        cancelled_at = time.monotonic()
        driver.find_element(By.ID, "cancel").click()
        wait.until(lambda d: "cancelled by the client" in d.find_element(By.ID, "status").text)
        took = time.monotonic() - cancelled_at
        if took > 5:
            fail("the cancelled plan took %.1f s to end" % took)
        legs = driver.find_elements(By.CSS_SELECTOR, "#legs li")
        second = driver.find_element(By.ID, "status").text
        if second.startswith("solved") != (len(legs) == 3):
            fail("%d legs listed after the third plan ended %r" % (len(legs), second))
        time.sleep(0.3)  # the image overlays' last pixels
        driver.save_screenshot(screenshot)
        print("third leg: " + second)
        print("solved: %s; %d path segments, profile of %s samples, downloads %s; screenshot %s"
              % (status, segments, drawn, ", ".join(links), screenshot))
    finally:
        if driver is not None:
            driver.quit()
        server.terminate()
        try:
            server.wait(timeout=10)
        except subprocess.TimeoutExpired:
            server.kill()
            fail("stp serve did not stop on SIGTERM")
        profile.cleanup()
    if server.returncode != 0:
        fail("stp serve exited with %d after SIGTERM" % server.returncode)


if __name__ == "__main__":
    main()
