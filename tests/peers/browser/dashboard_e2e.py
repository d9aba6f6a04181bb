#!/usr/bin/python3
"""The director's page in Debian's headless Chromium, driven by Debian's python3-selenium:
open the dashboard of a live run, read back where the page draws each drone and when (against the page's
mission clock), press START_RACE, take drone1's gimbal by hand (pan it left with the arrow key for a
second, zoom in, hand it back) and press the alarm of one drone as a director would (each confirmed), save
screenshots. Prints one JSON object; the C++ test (dashboard_browser_test.cpp) judges it.

Phase "studio", on a dashboard of its own once the run has ended: the run's recording replayed to its end
with the scrubber; then the Design mode: a broken mission shows the validator's errors with their lines;
PREVIEW_MISSION is opened, its plan shown, one shot's delay edited and a rail point dragged on the map, and
its preview played to the end.

  dashboard_e2e.py live URL SCREENSHOT_DIR ALARM_DRONE
  dashboard_e2e.py studio URL SCREENSHOT_DIR PREVIEW_MISSION
"""
import json
import sys
import time

from selenium import webdriver
from selenium.webdriver.chrome.options import Options
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys
from selenium.webdriver.support.ui import WebDriverWait

phase, url, shots, argument = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
options = Options()
for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--window-size=1400,900"):
    options.add_argument(a)
try:
    driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
except Exception as e:  # noqa: BLE001 - a machine where the driver cannot run: the test says skipped, and why
    print(json.dumps({"skipped": f"chromedriver cannot start here: {type(e).__name__}: {e}".strip()}))
    sys.exit(0)
out = {"samples": [], "errors": []}
now = "return window.cinefleet.missionNow();"
studio = "window.cinefleet.studio"


def live_phase(out):
    alarm_drone = argument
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
    out["severe"] = [e["message"] for e in driver.get_log("browser") if e["level"] == "SEVERE"]
    # drone1's gimbal by hand, mid-shot: taken (confirmed), panned left for a second with the arrow key,
    # zoomed in twice, handed back; where the camera looked, from the page's own read-out.
    now = "return window.cinefleet.missionNow();"
    last_heading = "const g = window.cinefleet.gimbalLog.filter(s => s.drone === 'drone1'); " \
                   "return g.length ? g[g.length - 1] : null;"
    WebDriverWait(driver, 10).until(lambda d: d.execute_script(last_heading))
    gimbal = {"before": driver.execute_script(last_heading)}
    driver.execute_script("document.getElementById('gimbal-take').click();")
    WebDriverWait(driver, 5).until(lambda d: d.switch_to.alert)
    driver.switch_to.alert.accept()
    gimbal["taken_at"] = driver.execute_script(now)
    time.sleep(1.0)  # the page's read-out twice a second: one from after the take
    gimbal["held_still"] = driver.execute_script(last_heading)
    gimbal["key_down_at"] = driver.execute_script(now)
    ActionChains(driver).key_down(Keys.ARROW_LEFT).perform()
    time.sleep(1.0)
    ActionChains(driver).key_up(Keys.ARROW_LEFT).perform()
    gimbal["key_up_at"] = driver.execute_script(now)
    ActionChains(driver).send_keys("++").perform()
    time.sleep(1.2)
    gimbal["panned"] = driver.execute_script(last_heading)
    gimbal["zoom"] = driver.execute_script("return window.cinefleet.hand.zoom;")
    gimbal["shown"] = driver.execute_script("return document.getElementById('gimbal-state').innerText;")
    gimbal["held_row"] = driver.execute_script("return document.getElementById('drone-drone1').className;")
    driver.save_screenshot(shots + "/dashboard-gimbal-by-hand.png")
    driver.execute_script("document.getElementById('gimbal-release').click();")
    gimbal["handed_back_at"] = driver.execute_script(now)
    time.sleep(2.5)
    gimbal["after"] = driver.execute_script(last_heading)
    gimbal["shown_after"] = driver.execute_script("return document.getElementById('gimbal-state').innerText;")
    out["gimbal"] = gimbal
    # The director's re-planning: finish-side (after the overview) taken out of what is left, confirmed.
    WebDriverWait(driver, 10).until(lambda d: d.execute_script(
        "const b = document.getElementById('take-out-shot-finish-side'); return b && !b.disabled;"))
    driver.execute_script("document.getElementById('take-out-shot-finish-side').click();")
    WebDriverWait(driver, 5).until(lambda d: d.switch_to.alert)
    driver.switch_to.alert.accept()
    out["take_out_confirmed_at"] = driver.execute_script(now)
    WebDriverWait(driver, 10).until(lambda d: "taken out" in d.execute_script(
        "return document.getElementById('shot-finish-side').innerText;"))
    out["take_out_row"] = driver.execute_script("return document.getElementById('shot-finish-side').innerText;")
    # Pressed again (the button is disabled now: as a second tab or a double click would send it): refused.
    out["second_press"] = driver.execute_async_script("""
      const done = arguments[arguments.length - 1];
      fetch('/api/event', {method: 'POST', headers: {'Content-Type': 'application/json'},
                           body: JSON.stringify({event: 'START_RACE'})})
        .then(r => r.json().then(j => done({status: r.status, error: j.error})));""")
    # The alarm of one drone: it lands, the other goes on.
    driver.execute_script(f"document.getElementById('alarm-{alarm_drone}').click();")
    WebDriverWait(driver, 5).until(lambda d: d.switch_to.alert)
    driver.switch_to.alert.accept()
    out["alarm_confirmed_at"] = driver.execute_script("return window.cinefleet.missionNow();")
    landed = f"return (window.cinefleet.state.sections.drones['{alarm_drone}'] || {{}}).flight_state"
    WebDriverWait(driver, 120).until(lambda d: (d.execute_script(landed) or "").startswith("landed"))
    out["alarm_drone_state"] = driver.execute_script(landed)
    out["alarms_shown"] = driver.execute_script("return document.getElementById('alarms').innerText")
    driver.save_screenshot(shots + "/dashboard-alarm.png")


def studio_phase(out):
    preview_mission = argument
    # The finished run's recording, chosen in the Replay mode, played at 16x to its end; then scrubbed.
    WebDriverWait(driver, 20).until(lambda d: d.execute_script("return window.cinefleet.ready === true;"))
    driver.execute_script("document.getElementById('mode-replay').click();")
    WebDriverWait(driver, 20).until(lambda d: d.execute_script(
        "return [...document.querySelectorAll('#replay-list li')].some(l => l.textContent.startsWith('run.mcap'));"))
    driver.execute_script("document.getElementById('player-speed').value = '16';")
    driver.execute_script(
        "[...document.querySelectorAll('#replay-list li')].find(l => l.textContent.startsWith('run.mcap')).click();")
    WebDriverWait(driver, 120).until(lambda d: d.execute_script(
        f"const p = {studio}.player; return p.doc && !p.playing && p.t >= p.doc.end - 1e-6;"))
    out["replay"] = driver.execute_script(f"""
      const p = {studio}.player, s = window.cinefleet.state.sections;
      return {{start: p.doc.start, end: p.doc.end, t: p.t, state: s.mission.state, events: s.events.raised,
               drones: Object.fromEntries(Object.entries(s.drones).map(([k, d]) => [k, d.position])),
               alarms: (s.alarms || []).length,
               tiles_loaded: document.querySelectorAll('img.leaflet-tile-loaded').length,
               tiles_failed: [...document.querySelectorAll('img.leaflet-tile')].filter(
                 i => i.complete && i.naturalWidth === 0).length}};""")
    driver.save_screenshot(shots + "/dashboard-replay-end.png")
    # Design: a mission with a mistake on line 24 shows it, with its line.
    driver.execute_script("document.getElementById('mode-design').click();")
    broken = open(preview_mission).read().replace("duration: 18", "duration: -18", 1)
    driver.execute_async_script(f"const done = arguments[arguments.length - 1]; "
                                f"{studio}.openDesign('broken.yaml', arguments[0]).then(done);", broken)
    out["broken"] = driver.execute_script("return document.getElementById('design-errors').innerText;")
    # The mission itself, opened from its file; its plan shown; the overview's delay set to 2 s in the
    # table and the approach's first rail point dragged 40 px east on the map, each applied to the text.
    driver.find_element(By.ID, "design-file").send_keys(preview_mission)
    WebDriverWait(driver, 60).until(lambda d: d.execute_script(
        f"const c = {studio}.design.check; return c && c.name === 'parkour.yaml' && c.ok;"))
    out["design_plan"] = driver.execute_script("return document.getElementById('design-plan').innerText;")
    out["design_shot_drone"] = driver.execute_script(f"return {studio}.design.check.plan.shot_drone;")
    driver.save_screenshot(shots + "/dashboard-design.png")
    driver.execute_script("document.getElementById('delay-overview').value = 2;")
    driver.execute_async_script(f"const done = arguments[arguments.length - 1]; {studio}.applyEdits().then(() => done());")
    marker = driver.find_element(By.CSS_SELECTOR, "img.leaflet-marker-icon[title='approach rail point 0']")
    before_text = driver.execute_script(f"return {studio}.design.text;")
    ActionChains(driver).drag_and_drop_by_offset(marker, 40, 0).perform()
    WebDriverWait(driver, 10).until(lambda d: d.execute_script(f"return {studio}.design.text;") != before_text)
    out["edited_text"] = driver.execute_script(f"return {studio}.design.text;")
    out["edited_ok"] = driver.execute_script(f"return {studio}.design.check.ok;")
    # Previewed: simulated at preview speed, then played to its end on the map and timeline.
    driver.execute_script("document.getElementById('design-preview').click();")
    WebDriverWait(driver, 240).until(lambda d: d.execute_script(
        f"const p = {studio}.player; return p.doc && p.title.startsWith('preview of') && !p.playing && "
        f"p.t >= p.doc.end - 1e-6;"))
    out["preview"] = driver.execute_script(f"""
      const p = {studio}.player, s = window.cinefleet.state.sections;
      return {{start: p.doc.start, end: p.doc.end, t: p.t, title: p.title, state: s.mission.state,
               drones: Object.fromEntries(Object.entries(s.drones).map(([k, d]) => [k, d.flight_state])),
               out: p.doc.preview.out, final_state: p.doc.preview.final_state,
               keyframes: p.doc.keyframes.length, deltas: p.doc.deltas.length,
               timeline: document.getElementById('timeline').querySelectorAll('rect').length}};""")
    driver.save_screenshot(shots + "/dashboard-preview-end.png")
    # Scrubbed back to the middle: the drones are flying there.
    out["preview_middle"] = driver.execute_script(f"""
      const p = {studio}.player; document.getElementById('player-scrub').value = (p.doc.start + p.doc.end) / 2;
      document.getElementById('player-scrub').dispatchEvent(new Event('input'));
      return Object.values(window.cinefleet.state.sections.drones).map(d => d.flight_state);""")
    driver.save_screenshot(shots + "/dashboard-preview-middle.png")


try:
    driver.get(url)
    if phase == "live":
        live_phase(out)
    else:
        studio_phase(out)
    # Every error the page logged, but the deliberate second press's 409.
    severe = out.pop("severe", []) + [e["message"] for e in driver.get_log("browser")
               if e["level"] == "SEVERE" and not ("/api/event" in e["message"] and "409" in e["message"])]
    out["browser_log"] = severe
except Exception as e:  # noqa: BLE001 - the test prints why the page failed
    out["errors"].append(f"{type(e).__name__}: {e}")
    driver.save_screenshot(shots + "/dashboard-failed.png")
finally:
    driver.quit()
print(json.dumps(out))
