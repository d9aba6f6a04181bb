#!/usr/bin/env bash
# Makes the DDS Security files of a deployment (docs/security.md):
#   make-pki.sh OUT HOST...          e.g. make-pki.sh /etc/cinefleet/pki ground drone1 drone2
#   make-pki.sh --check OUT HOST...  verifies an existing folder (Fast DDS says nothing when a file is wrong)
# OUT/identity_ca_cert.pem     identity CA (ECDSA P-256): signs the hosts' certificates
# OUT/permissions_ca_cert.pem  a separate permissions CA that signs no certificate: it signs the governance
#                              and the permissions. With one CA for both, Debian's Fast DDS 2.9.1 (no fix for
#                              CVE-2023-24010) lets any certificate holder sign itself "publish everything".
# OUT/governance.smime         every topic encrypted, only permitted participants join
# OUT/HOST/{cert,key}.pem      the host's identity; OUT/HOST/permissions.smime what it may publish and read,
#                              written from the topic table by `cinefleet security permissions HOST`
# The CA keys stay in OUT/ca-keys/: copy only OUT/*.pem, OUT/governance.smime and OUT/HOST/ to each host.
set -euo pipefail
check_only=0
if [[ "${1:-}" == "--check" ]]; then check_only=1; shift; fi
if [[ $# -lt 2 ]]; then
  echo "usage: $0 [--check] OUT HOST..." >&2
  exit 2
fi
out=$1; shift
hosts=("$@")
here="$(cd "$(dirname "$0")/../.." && pwd)"
cinefleet="${CINEFLEET:-$here/build/bin/cinefleet}"
command -v openssl > /dev/null || { echo "make-pki.sh: openssl is not installed (apt-get install openssl)" >&2; exit 1; }
[[ -x "$cinefleet" ]] || { echo "make-pki.sh: $cinefleet not built (./deploy/build.sh)" >&2; exit 1; }

verify() {
  openssl verify -CAfile "$out/identity_ca_cert.pem" "$out/$1/cert.pem" > /dev/null
  openssl smime -verify -in "$out/$1/permissions.smime" -CAfile "$out/permissions_ca_cert.pem" -text \
    -out /dev/null 2> /dev/null || { echo "make-pki.sh: $out/$1/permissions.smime: bad signature" >&2; exit 1; }
  # The subject in the permissions must be the certificate's, in RFC 2253 order.
  local subject
  subject=$(openssl x509 -in "$out/$1/cert.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')
  grep -q "<subject_name>$subject</subject_name>" "$out/$1/permissions.smime" ||
    { echo "make-pki.sh: $out/$1/permissions.smime: not for $subject" >&2; exit 1; }
}

if [[ $check_only == 1 ]]; then
  openssl smime -verify -in "$out/governance.smime" -CAfile "$out/permissions_ca_cert.pem" -text -out /dev/null \
    2> /dev/null || { echo "make-pki.sh: $out/governance.smime: bad signature" >&2; exit 1; }
  for h in "${hosts[@]}"; do verify "$h"; done
  echo "make-pki.sh: $out is valid for ${hosts[*]}"
  exit 0
fi

mkdir -p "$out/ca-keys"
chmod 700 "$out/ca-keys"
ca() {  # NAME CN KEYUSAGE
  openssl ecparam -name prime256v1 -genkey -noout -out "$out/ca-keys/$1_key.pem"
  openssl req -x509 -new -key "$out/ca-keys/$1_key.pem" -sha256 -days 3650 -subj "/O=cinefleet/CN=$2" \
    -addext "basicConstraints=critical,CA:TRUE" -addext "keyUsage=critical,$3" -out "$out/$1_cert.pem"
}
ca identity_ca "cinefleet identity CA" "keyCertSign,cRLSign"
# S/MIME signer: OpenSSL's PKCS7_verify wants digitalSignature on it.
ca permissions_ca "cinefleet permissions CA" "keyCertSign,cRLSign,digitalSignature"

sign() {  # IN OUT
  openssl smime -sign -in "$1" -text -out "$2" -signer "$out/permissions_ca_cert.pem" \
    -inkey "$out/ca-keys/permissions_ca_key.pem"
}
"$cinefleet" security governance > "$out/governance.xml"
sign "$out/governance.xml" "$out/governance.smime"

ext=$(mktemp)
trap 'rm -f "$ext"' EXIT
printf "basicConstraints=CA:FALSE\nkeyUsage=critical,digitalSignature,keyAgreement\n" > "$ext"
for h in "${hosts[@]}"; do
  mkdir -p "$out/$h"
  openssl ecparam -name prime256v1 -genkey -noout -out "$out/$h/key.pem"
  chmod 600 "$out/$h/key.pem"
  openssl req -new -key "$out/$h/key.pem" -subj "$("$cinefleet" security subject "$h" --openssl)" -out "$out/$h/cert.csr"
  openssl x509 -req -in "$out/$h/cert.csr" -CA "$out/identity_ca_cert.pem" -CAkey "$out/ca-keys/identity_ca_key.pem" \
    -CAcreateserial -sha256 -days 3650 -extfile "$ext" -out "$out/$h/cert.pem" 2> /dev/null
  rm -f "$out/$h/cert.csr"
  "$cinefleet" security permissions "$h" > "$out/$h/permissions.xml"
  sign "$out/$h/permissions.xml" "$out/$h/permissions.smime"
  verify "$h"
done
rm -f "$out"/*.srl
echo "make-pki.sh: identity CA, permissions CA, governance and ${hosts[*]} in $out"
