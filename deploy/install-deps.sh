#!/usr/bin/env bash
# Installs the Debian 12 packages cinefleet builds and runs with (only the missing ones).
set -euo pipefail
packages=(
  cmake g++ ninja-build pkg-config
  libfastrtps-dev fastddsgen          # Fast DDS 2.9 and its IDL code generator
  libyaml-cpp-dev                     # configuration and mission files (with line numbers)
  libgeographiclib-dev                # geodetic <-> local ENU
  libcli11-dev libspdlog-dev nlohmann-json3-dev
  libtinyxml2-dev                     # KML maps and the original MultiDrone mission XML
  libeigen3-dev                       # geometry
  libfcl-dev                          # collision checks of planned paths against no-fly zones
  libompl-dev                         # 3-D transit round obstacles with a floor and a ceiling (bridges)
  libopencv-imgproc-dev libopencv-imgcodecs-dev   # report picture (and the camera image later)
  libgtest-dev libgmock-dev libbenchmark-dev
  openssl                             # the DDS Security PKI (deploy/security/make-pki.sh)
  libssl-dev                          # SHA-256 for MAVLink 2 message signing
  libzstd-dev zlib1g-dev              # MCAP recordings: chunk compression, CRC-32
  liblzma-dev                         # PX4's events metadata (all_events.json.xz)
  libcpp-httplib-dev                  # the dashboard's HTTP server (header-only)
  libsqlite3-dev                      # the dashboard's map tiles from an MBTiles file
  libjs-leaflet                       # the dashboard's map, served from the build (no internet at the field)
  tshark                              # tests: no payload in clear on the wire with DDS Security
  cyclonedds-dev cyclonedds-tools     # tests: another vendor's DDS (idlc) reads and writes our topics
  chromium chromium-driver python3-selenium   # tests: the dashboard in a headless browser
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Tests: independent peers from npm (node-mavlink), installed at test time. Any node and npm will do: a
# NodeSource nodejs brings its own npm, with which Debian's npm package cannot be installed.
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  missing+=(nodejs npm)
fi
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "cinefleet: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
