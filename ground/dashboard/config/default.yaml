# cinefleet-dashboard: the director's page (docs/dashboard.md).
dashboard:
  bind: 127.0.0.1        # beyond loopback (0.0.0.0, the LTE address) only with a token
  port: 8080             # 0: any free port (printed)
  token: ""              # "": a new one each run when bound beyond loopback (printed once)
  web_dir: ""            # "": the build's share/cinefleet/dashboard beside bin/
  leaflet_dir: /usr/share/javascript/leaflet   # Debian's libjs-leaflet
  push_rate: 10          # Hz: updates pushed to each page (wall time)
  connections: 24        # served at once; each open page holds one
