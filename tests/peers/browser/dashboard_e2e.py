#!/usr/bin/python3
"""The director's page in Debian's headless Chromium, driven by Debian's python3-selenium (issue 20):
open the dashboard of a live run, read back where the page draws each drone and when (against the page's
mission clock), press START_RACE and the alarm of one drone as a director would (each confirmed), save
screenshots. Prints one JSON object; the C++ test (dashboard_browser_test.cpp) judges it.

  dashboard_e2e.py URL SCREENSHOT_DIR ALARM_DRONE
"""
import json
import sys
import time

from selenium import webdriver
from selenium.webdriver.chrome.options import Options
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.support.ui import WebDriverWait

url, shots, alarm_drone = sys.argv[1], sys.argv[2], sys.argv[3]
options = Options()
for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--window-size=1400,900"):
    options.add_argument(a)
try:
    driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
except Exception as e:  # noqa: BLE001 - a machine where the driver cannot run: the test says skipped, and why
    print(json.dumps({"skipped": f"chromedriver cannot start here: {type(e).__name__}: {e}".strip()}))
    sys.exit(0)
out = {"samples": [], "errors": []}
try:
    driver.get(url)
    read_drones = """
      const rows = [...document.querySelectorAll('#drones tbody tr')];
      return {now: window.cinefleet.missionNow(), drones: rows.map(r => ({id: r.id.slice(6), x: +r.dataset.x,
              y: +r.dataset.y, stamp: +r.dataset.stamp, text: r.innerText}))};"""
    WebDriverWait(driver, 30).until(lambda d: len(d.execute_script(read_drones)["drones"]) >= 2)
    # Where the page draws the drones, ten times a second for three seconds.
    for _ in range(30):
        out["samples"].append(driver.execute_script(read_drones))
        time.sleep(0.1)
    # drone1's camera, as the simulator renders it, in the page.
    driver.execute_script("document.getElementById('camera-drone1').click();")
    image = "const i = document.getElementById('camera-img'); return i.dataset.stamp ? " \
            "{width: i.naturalWidth, height: i.naturalHeight, stamp: +i.dataset.stamp, " \
            "now: window.cinefleet.missionNow()} : null;"
    WebDriverWait(driver, 15).until(lambda d: d.execute_script(image))
    out["camera"] = driver.execute_script(image)
    driver.save_screenshot(shots + "/dashboard-live.png")
    # START_RACE, once it can be raised: pressed, confirmed.
    button = "document.getElementById('event-START_RACE')"
    WebDriverWait(driver, 60).until(lambda d: d.execute_script(f"return {button} && !{button}.disabled"))
    out["start_race_clicked_at"] = driver.execute_script(f"{button}.click(); return window.cinefleet.missionNow();")
    WebDriverWait(driver, 5).until(lambda d: d.switch_to.alert)
    driver.switch_to.alert.accept()
    out["start_race_confirmed_at"] = driver.execute_script(
        "return window.cinefleet.sent.find(c => c.path === '/api/event').confirmed_at;")
    WebDriverWait(driver, 10).until(lambda d: "✓" in d.execute_script(f"return {button}.textContent"))
    out["start_race_button"] = driver.execute_script(f"return {button}.textContent + ({button}.disabled ? ' disabled' : '')")
    driver.save_screenshot(shots + "/dashboard-start-race.png")
    severe = [e["message"] for e in driver.get_log("browser") if e["level"] == "SEVERE"]
    # Pressed again (the button is disabled now: as a second tab or a double click would send it): refused.
    out["second_press"] = driver.execute_async_script("""
      const done = arguments[arguments.length - 1];
      fetch('/api/event', {method: 'POST', headers: {'Content-Type': 'application/json'},
                           body: JSON.stringify({event: 'START_RACE'})})
        .then(r => r.json().then(j => done({status: r.status, error: j.error})));""")
    # The alarm of one drone: it lands, the other goes on.
    time.sleep(3)
    driver.execute_script(f"document.getElementById('alarm-{alarm_drone}').click();")
    WebDriverWait(driver, 5).until(lambda d: d.switch_to.alert)
    driver.switch_to.alert.accept()
    out["alarm_confirmed_at"] = driver.execute_script("return window.cinefleet.missionNow();")
    landed = f"return (window.cinefleet.state.sections.drones['{alarm_drone}'] || {{}}).flight_state"
    WebDriverWait(driver, 120).until(lambda d: (d.execute_script(landed) or "").startswith("landed"))
    out["alarm_drone_state"] = driver.execute_script(landed)
    out["alarms_shown"] = driver.execute_script("return document.getElementById('alarms').innerText")
    driver.save_screenshot(shots + "/dashboard-alarm.png")
    # Every error the page logged, but the deliberate second press's 409.
    severe += [e["message"] for e in driver.get_log("browser")
               if e["level"] == "SEVERE" and not ("/api/event" in e["message"] and "409" in e["message"])]
    out["browser_log"] = severe
except Exception as e:  # noqa: BLE001 - the test prints why the page failed
    out["errors"].append(f"{type(e).__name__}: {e}")
    driver.save_screenshot(shots + "/dashboard-failed.png")
finally:
    driver.quit()
print(json.dumps(out))
