# cinefleet-dashboard: the director's page (docs/dashboard.md).
dashboard:
  bind: 127.0.0.1        # beyond loopback (0.0.0.0, the LTE address) only with a token
  port: 8080             # 0: any free port (printed)
  token: ""              # "": a new one each run when bound beyond loopback (printed once)
  web_dir: ""            # "": the build's share/cinefleet/dashboard beside bin/
  leaflet_dir: /usr/share/javascript/leaflet   # Debian's libjs-leaflet
  push_rate: 10          # Hz: updates pushed to each page (wall time)
  connections: 24        # served at once; each open page holds one
  recordings_dir: ""     # the recordings the page can play (cinefleet run: its output folder); "": none
  tiles: ""              # map tiles from this machine: a Z/X/Y folder or an .mbtiles file; "": ENU metres only
  studio_dir: ""         # where designed missions and their previews are kept; "": a new folder in /tmp
  preview:               # a designed mission flown in simulation before any drone flies
    speed: 8             # mission clock rate of the preview run
    timeout: 900         # mission s
  gimbal:                # a drone's gimbal and lens held by hand (docs/dashboard.md)
    resend_rate: 5       # Hz (mission time): the hold written again (the drone lets go after 1 s of wall-time silence)
    page_timeout: 2.0    # s (wall time) without the holding page's post: handed back for it
