#!/usr/bin/env bash
# Creates groove's DDS Security artefacts in OUT_DIR (default ./pki): a certificate authority, one
# identity (ECDSA P-256 key + certificate) per component, a governance document that encrypts and
# signs discovery, liveliness and data and admits only authenticated participants, and per-component
# permissions granting each component exactly the topics it publishes and subscribes:
# only groove-wbc may publish wbc/command, only groove-bridge hal/state, and so on.
# Everything is signed by the CA (S/MIME). Run it again to make a fresh set.
# usage: make-pki.sh [OUT_DIR] [DOMAIN_ID]
set -euo pipefail
out=${1:-pki}
domain=${2:-0}
days=3650
mkdir -p "$out"
cd "$out"

subject() { echo "/C=ES/O=groove/CN=$1"; }

# Certificate authority (identity CA and permissions CA are the same here).
openssl ecparam -name prime256v1 -genkey -noout -out ca_key.pem
openssl req -x509 -new -key ca_key.pem -sha256 -days $days -subj "$(subject "groove CA")" -out ca_cert.pem 2>/dev/null

# component: published topics | subscribed topics
declare -A publishes subscribes
publishes[bridge]="hal/state hal/status system/heartbeat sim/ground_truth"
subscribes[bridge]="wbc/command system/mode sim/disturbance"
publishes[estimator]="estimator/state system/heartbeat"
subscribes[estimator]="hal/state planner/reference"
publishes[planner]="planner/reference system/heartbeat"
subscribes[planner]="estimator/state hal/state hal/status operator/command sim/ground_truth"
publishes[wbc]="wbc/command wbc/grf system/heartbeat"
subscribes[wbc]="estimator/state hal/state planner/reference sim/ground_truth"
publishes[recorder]="system/heartbeat"
subscribes[recorder]="*"
publishes[launch]=""
subscribes[launch]="system/heartbeat"
publishes[scenario]="system/mode system/heartbeat"
subscribes[scenario]="hal/state hal/status estimator/state planner/reference wbc/command wbc/grf sim/ground_truth"
publishes[operator]="system/mode operator/command sim/disturbance"
subscribes[operator]="system/heartbeat hal/status"

# The list is split by read, not by an unquoted expansion: that would expand the recorder's '*' into
# the file names of the current folder.
topics_xml() {
  local -a topics
  read -r -a topics <<< "$1"
  printf '          <topic>%s</topic>\n' "${topics[@]}"
}

cat > governance.xml <<GOV
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id>$domain</id></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
GOV
openssl smime -sign -in governance.xml -text -out governance.smime -signer ca_cert.pem -inkey ca_key.pem

for component in "${!publishes[@]}"; do
  mkdir -p "$component"
  openssl ecparam -name prime256v1 -genkey -noout -out "$component/key.pem"
  openssl req -new -key "$component/key.pem" -subj "$(subject "groove-$component")" -out "$component/req.csr" 2>/dev/null
  openssl x509 -req -in "$component/req.csr" -CA ca_cert.pem -CAkey ca_key.pem -CAcreateserial -days $days -sha256 \
    -out "$component/cert.pem" 2>/dev/null
  rm "$component/req.csr"
  # Fast DDS matches subject_name in RFC 2253 order (CN first); any other order rejects silently.
  name=$(openssl x509 -in "$component/cert.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')
  {
    cat <<PERM
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="groove-$component">
      <subject_name>$name</subject_name>
      <validity><not_before>2020-01-01T00:00:00</not_before><not_after>2099-12-31T23:59:59</not_after></validity>
      <allow_rule>
        <domains><id>$domain</id></domains>
PERM
    if [ -n "${publishes[$component]}" ]; then
      printf '        <publish>\n          <topics>\n'; topics_xml "${publishes[$component]}"; printf '          </topics>\n        </publish>\n'
    fi
    if [ -n "${subscribes[$component]}" ]; then
      printf '        <subscribe>\n          <topics>\n'; topics_xml "${subscribes[$component]}"; printf '          </topics>\n        </subscribe>\n'
    fi
    cat <<PERM
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
PERM
  } > "$component/permissions.xml"
  openssl smime -sign -in "$component/permissions.xml" -text -out "$component/permissions.smime" \
    -signer ca_cert.pem -inkey ca_key.pem
done
echo "make-pki: CA, governance and identities for: ${!publishes[*]} in $(pwd)"
